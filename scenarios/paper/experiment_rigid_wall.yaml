# A replica of the paper's experiment (sections 4.4-4.5, Table exp_table): the tool presses a
# rigid wall, the desired force ramps from 0 to 5 N from t = 10 s, then the base drives along the
# wall at 0.16 m/s; after release, full motion control. The paper's robot was a Rokae SR3 on an
# Atien TT15; this replica keeps mmbench's UR5e on its base, with the paper's experiment gains
# and torque limits.
name: experiment_rigid_wall
description: rigid wall, force ramp 0-5 N from 10 s, base along the wall at 0.16 m/s from 14 s
duration: 45.0                # s
seed: 1

robot:
  scene: ../../models/scene.xml
  nominal_urdf: ../../models/ur5e_nominal.urdf
  # the start pose (docs/paper_facts.md#start-pose)
  initial_q: [0.6051, -1.5177, 2.1652, 2.4940, -0.6051, 0.0]   # rad
  # the experiment's safety limits [6, 6, 3, 2, 2, 2] N m (paper 4.4) were for its 3 kg-payload
  # Rokae SR3: they cannot hold a UR5e, whose gravity torque at the start pose is 17 N m on
  # joint 2 (with them the arm falls and the run diverges at 0.55 s). The UR5e's own limits:
  torque_limits: [150.0, 150.0, 150.0, 28.0, 28.0, 28.0]   # N m

control:
  period: 0.008               # s
  controller: C1

base:
  motion:
    start_time: 14.0          # s: "after changing the desired force" (paper 4.4): the ramp ends at 12 s
    forward_speed: 0.16       # m/s (paper 4.4)
    forward_accel: 2.0        # m/s^2 (MiR-100 limit, docs/paper_facts.md#base)

wall:
  # the stiff wall of the paper's Gazebo code (docs/paper_facts.md#wall); with K_f = 1 the
  # sampled force loop is stable on it (docs/paper_facts.md#force-loop-stability)
  stiffness: 1809500.0        # N/m
  damping: 1470.0             # N s/m
  friction: 0.2               # our choice, as in the simulation scenarios
  face_y: 0.8                 # m

sensors:
  # "sensor noise as on the real robot": our choice for a 6-axis sensor of a few tens of N range
  # and for wheel odometry
  ft_force_noise: 0.2         # N
  ft_torque_noise: 0.01       # N m
  odom_linear_noise: 0.01     # m/s (the paper's code, docs/paper_facts.md#noise)
  odom_angular_noise: 0.01    # rad/s

task:
  approach_start: 2.0         # s: to the wall before the force ramp (our choice)
  contact_start: 8.0          # s: motion/force mode, the tool at the wall
  force_times: [10.0]         # s (paper 4.4)
  force_levels: [5.0]         # N
  force_ramp: 2.0             # s: "gradually changed by a ramp function" (length: our choice)
  release_start: 35.0         # s
  release_end: 38.0           # s: full motion control for the last 7 s
  K_f: [0.0, 1.0, 0.0, 0.0, 0.0, 0.0]   # paper 4.4
  wipe_amplitude: 0.0         # no wiping in z in the experiment

task_control:
  K_d: [25.0, 25.0, 25.0, 2.5, 2.5, 2.5]   # paper 4.4
  D_d: [10.0, 10.0, 10.0, 1.0, 1.0, 1.0]   # paper 4.4
  G_f2:                                    # 3/(s + 3) on every axis (paper 4.4)
    - {num: [3.0], den: [1.0, 3.0]}
    - {num: [3.0], den: [1.0, 3.0]}
    - {num: [3.0], den: [1.0, 3.0]}
    - {num: [3.0], den: [1.0, 3.0]}
    - {num: [3.0], den: [1.0, 3.0]}
    - {num: [3.0], den: [1.0, 3.0]}
  G_f1_factor: 1.0            # G_f1 as in the simulation study
