# The paper's validation of the dynamic-coupling model (section 4.2, Fig. "verification"): the
# base runs the high-dynamic trajectory of high_dynamic.yaml while the arm holds a fixed joint
# position, and the mount F/T sensor's wrench (less the arm's weight) is compared with the
# coupling model's prediction from the base twist (mmbench coupling, src/studies/).
name: coupling_validation
description: arm held at the paper's joint position while the base runs the high-dynamic motion
duration: 40.0                # s: 10 s at rest (the static part), 30 s of motion (our choice)
seed: 1                       # the random base motion and the odometry noise

robot:
  scene: ../../models/scene.xml
  nominal_urdf: ../../models/ur5e_nominal.urdf
  # "the manipulator applies joint impedance control to maintain the joint position of
  # [1, 0.14, -1.45, 4.41, -1.35, 0]" (paper 4.2)
  initial_q: [1.0, 0.14, -1.45, 4.41, -1.35, 0.0]   # rad
  joint_friction: 2.0         # N m, Coulomb on every joint (docs/paper_facts.md#ur5e-arm)
  joint_damping: 0.2          # N m s/rad, viscous on every joint (same source)

control:
  period: 0.008               # s: 125 Hz (paper section 4.1)
  controller: joint_pd        # the paper's joint hold (4.2); our joint PD with nominal gravity

base:
  kv_linear: 4000.0           # N s/m: as high_dynamic.yaml (our choice)
  kv_yaw: 400.0               # N m s/rad: as high_dynamic.yaml (our choice)
  kp_position: 1.0            # 1/s: as high_dynamic.yaml (our choice)
  motion:
    start_time: 10.0          # s (docs/paper_facts.md#timeline)
    forward_speed: 0.2        # m/s (paper section 4.3)
    forward_accel: 2.0        # m/s^2: the MiR-100's acceleration limit (docs/paper_facts.md#base)
    # "random changes in the movement of the mobile base" (paper 4.3): as high_dynamic.yaml,
    # our choice of 0.02 m/s, 0.02 m/s, 0.02 rad/s RMS in the band 0.1-0.5 Hz
    random_rms: [0.02, 0.02, 0.02]
    random_band: [0.1, 0.5]   # Hz
    # the lateral sinusoid (paper 4.3): 8 s period, +-0.064 m (docs/paper_facts.md#base-motions)
    lateral_amplitude: 0.064  # m
    lateral_period: 8.0       # s
    # the yaw oscillation (docs/paper_facts.md#base-motions): our choice, 0.05 rad, same period
    yaw_amplitude: 0.05       # rad
    yaw_period: 8.0           # s

sensors:
  ft_force_noise: 0.1         # N std on the flange force (our choice, as high_dynamic.yaml)
  ft_torque_noise: 0.005      # N m std on the flange torque (our choice)
  odom_linear_noise: 0.01     # m/s std on the base velocity (docs/paper_facts.md#noise)
  odom_angular_noise: 0.01    # rad/s std on the base yaw rate (same)

task:
  # the wiping timeline pushed beyond the run: the tool never approaches the wall (our choice)
  approach_start: 40.0        # s: = duration
  contact_start: 41.0         # s
  release_start: 42.0         # s
  release_end: 43.0           # s
  force_times: [41.0]         # s
  force_levels: [0.0]         # N

task_control:
  # G_f1 = 36/(s^2 + 8.485 s + 36) (the defaults; docs/paper_facts.md#filters): its s G_f1
  # differentiates the odometry's base twist for the predicted coupling wrench, discretized by
  # Tustin's rule
  discretization: tustin
