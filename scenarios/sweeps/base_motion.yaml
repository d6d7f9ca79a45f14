# Where does each controller break when the base moves faster and shakes harder? The forward
# speed (the paper: 0.2 m/s; 0.6 m/s keeps the tool on the 60 m wall until the release) against
# the amplitude of the high-dynamic lateral sinusoid (the paper's derived 0.064 m, its 8 s period
# kept, so the peak lateral acceleration is 0.62 m/s^2 per metre of amplitude). The yaw
# oscillation and the random velocity changes stay as in the paper's scenario file.
name: base_motion
scenario: ../paper/high_dynamic.yaml
controllers: [C1, C2, C3, C4]
seeds: 2
seed: 1
axes:
  - {key: base.motion.forward_speed, values: [0.1, 0.2, 0.3, 0.45, 0.6]}          # m/s
  - {key: base.motion.lateral_amplitude, values: [0, 0.064, 0.128, 0.192, 0.256]}  # m
