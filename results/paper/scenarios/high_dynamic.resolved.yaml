# mmbench resolved scenario: every value this run used
# mmbench 0.1.0 (git 3d08a918d52e), MuJoCo 2.2.2; scenario hash 5e2460dd48dbbeee
name: "high_dynamic"  # scenario name, which names its files: A-Z a-z 0-9 _ . -
description: "low-dynamic plus a lateral sinusoid (8 s) and a yaw oscillation of the base"  # what the scenario is for
duration: 65  # simulated time (s)
seed: 1  # seed of every random source (noise, random base motion)
physics:  # the plant's integration
  timestep: 0.001  # physics time step (s)
control:  # the control loop
  period: 0.008  # control period, a whole number of physics steps (s)
  controller: "C1"  # controller id (mmbench run --help lists them)
robot:  # the simulated robot
  scene: "../../../models/scene.xml"  # MJCF scene of the plant; relative to the scenario file
  nominal_urdf: "../../../models/ur5e_nominal.urdf"  # URDF of the nominal model; relative to the scenario file
  nominal_root_link: "base_link"  # the nominal model's link at the arm's mount (the scene's body arm_base)
  initial_q: [0.6051, -1.5177, 2.1652, 2.494, -0.6051, 0]  # initial arm joint angles (rad)
  tool_extra_mass: 0  # payload added to the plant's tool beyond the F/T sensor; the controllers assume the tool's own mass, so they read its weight as a contact force (kg)
  tool_radius: 0.03  # radius of the plant's wiping sphere, centred 30 mm past the flange (m)
  joint_torque_disturbance: [0, 0, 0, 0, 0, 0]  # constant torque on the arm joints, unknown to the controllers (N m)
  torque_limits: [150, 150, 150, 28, 28, 28]  # torque limit of each arm actuator (N m)
  joint_friction: 2  # Coulomb friction of every arm joint (N m)
  joint_damping: 0.2  # viscous friction of every arm joint (N m s/rad)
nominal:  # the controllers' nominal model
  mass_scale: 1  # scale of every nominal link mass and inertia (-)
  payload_mass: 0  # point mass the nominal model adds at the tool (kg)
  armature: [0, 0, 0, 0, 0, 0]  # nominal rotor inertia per joint (kg m^2)
base:  # the mobile base
  kv_linear: 4000  # velocity gain of the x/y drives (N s/m)
  kv_yaw: 400  # velocity gain of the yaw drive (N m s/rad)
  kp_position: 1  # path-following gain: velocity added per metre (radian) off the commanded path (1/s)
  motion:  # commanded base velocity
    start_time: 10  # time the base starts moving (s)
    forward_speed: 0.2  # forward (world x) speed (m/s)
    forward_accel: 2  # acceleration of the forward ramp (m/s^2)
    stop_go_period: 0  # 0: drive on; else stop and go: ramp up, cruise, ramp down to rest within the first half of each period, rest the second half (s)
    lateral_amplitude: 0.064  # amplitude of the lateral (world y) position sinusoid (m)
    lateral_period: 8  # period of the lateral sinusoid (s)
    yaw_amplitude: 0.05  # amplitude of the yaw sinusoid (rad)
    yaw_period: 8  # period of the yaw sinusoid (s)
    random_rms: [0.02, 0.02, 0.02]  # RMS of the random velocity changes: v_x, v_y (m/s), yaw rate (rad/s)
    random_band: [0.1, 0.5]  # lowest and highest frequency of the random changes (Hz)
  suspension:  # heave, roll and pitch on spring-dampers
    enabled: false  # heave, roll and pitch of the base on spring-dampers; false: the base moves in x, y and yaw only
    heave_stiffness: 150000  # vertical stiffness of the suspension (N/m)
    heave_damping: 780  # vertical damping of the suspension (N s/m)
    roll_stiffness: 9375  # roll stiffness about the base's x axis on the floor (N m/rad)
    roll_damping: 75  # roll damping (N m s/rad)
    pitch_stiffness: 18375  # pitch stiffness about the base's y axis on the floor (N m/rad)
    pitch_damping: 115  # pitch damping (N m s/rad)
    wheelbase: 0.7  # distance of the front and rear wheels, where the floor input is taken (m)
    track: 0.5  # distance of the left and right wheels (m)
floor:  # the floor under the base's wheels (with base.suspension)
  bump_positions: []  # world x of each bump's crest (m)
  bump_heights: []  # height of each bump; negative: a dip (m)
  bump_lengths: []  # extent of each bump along x (m)
  roughness_rms: 0  # RMS height of the floor's roughness (m)
  roughness_band: [0.5, 5]  # lowest and highest wavenumber of the roughness (cycles per metre, 1/m)
wall:  # the compliant wall
  stiffness: 1000  # wall stiffness along its normal (N/m)
  damping: 100  # wall damping along its normal (N s/m)
  friction: 0.2  # friction coefficient of the wall against every body (-)
  face_y: 0.8  # world y of the wall face (m)
sensors:  # measurement noise and the sensors' error models
  ft_force_noise: 0.1  # std of the flange force noise (N)
  ft_torque_noise: 0.005  # std of the flange torque noise (N m)
  odom_position_noise: 0  # std of the base position noise (m)
  odom_yaw_noise: 0  # std of the base yaw noise (rad)
  odom_linear_noise: 0.01  # std of the base velocity noise (m/s)
  odom_angular_noise: 0.01  # std of the base yaw-rate noise (rad/s)
  imu_accel_noise: 0  # std of the base accelerometer's noise (m/s^2)
  imu_gyro_noise: 0  # std of the base gyro's noise (rad/s)
  imu:  # the base IMU's errors, sampled every physics step
    model: "ideal"  # ideal: MuJoCo's exact values (plus the white noise above); adis16470: the error model of the keys below, whose defaults are the ADIS16470's
    accel_bias: [0.00012748645, -0.00012748645, 0.00012748645]  # accelerometer's constant bias per axis (m/s^2)
    accel_bias_walk: 1.2748645e-05  # accelerometer's bias random walk: the bias's spread grows as this times sqrt(t) (m/s^2/sqrt(s))
    accel_noise_density: 0.001  # accelerometer's white noise density, before the band limit (m/s^2/sqrt(Hz))
    accel_scale: [0.001, -0.001, 0.001]  # accelerometer's scale factor error per axis (-)
    accel_misalignment: [0.0008726646259971648, -0.0008726646259971648, 0.0008726646259971648, -0.0008726646259971648, 0.0008726646259971648, -0.0008726646259971648]  # accelerometer's axis misalignment: axis x's sensitivity to y and z, y's to x and z, z's to x and y (rad)
    accel_bandwidth: 50  # cutoff of the accelerometer's second-order low-pass; 0: none (Hz)
    gyro_bias: [3.878509448876288e-05, -3.878509448876288e-05, 3.878509448876288e-05]  # gyro's constant bias per axis (rad/s)
    gyro_bias_walk: 3.8785094488762875e-06  # gyro's bias random walk: the bias's spread grows as this times sqrt(t) (rad/s/sqrt(s))
    gyro_noise_density: 0.00013962634015954637  # gyro's white noise density, before the band limit (rad/s/sqrt(Hz))
    gyro_scale: [0.001, -0.001, 0.001]  # gyro's scale factor error per axis (-)
    gyro_misalignment: [-0.0008726646259971648, 0.0008726646259971648, -0.0008726646259971648, 0.0008726646259971648, -0.0008726646259971648, 0.0008726646259971648]  # gyro's axis misalignment, in the order of accel_misalignment's (rad)
    gyro_bandwidth: 50  # cutoff of the gyro's second-order low-pass; 0: none (Hz)
    delay: 0.001  # age of the IMU's output, a whole number of physics steps (s)
  ft:  # the flange F/T sensor's errors, sampled every physics step
    model: "ideal"  # ideal: MuJoCo's exact values (plus the white noise above); ft300: the error model of the keys below, whose defaults are the FT 300-S's
    force_bias: [0, 0, 0]  # constant force bias per axis (N)
    torque_bias: [0, 0, 0]  # constant torque bias per axis (N m)
    force_bias_walk: 0.005  # force bias drift, a random walk: its spread grows as this times sqrt(t) (N/sqrt(s))
    torque_bias_walk: 0.00025  # torque bias drift, a random walk (N m/sqrt(s))
    bandwidth: 30  # cutoff of the sensor's second-order low-pass; 0: none (Hz)
joint_pd:  # joint PD hold (controller joint_pd)
  kp: [2000, 2000, 1000, 200, 200, 100]  # joint stiffness (N m/rad)
  kd: [80, 80, 40, 8, 8, 4]  # joint damping (N m s/rad)
task:  # the task-space reference: the wall-wiping timeline
  approach_start: 15  # the tool starts moving to the wall (s)
  contact_start: 20  # motion/force mode starts, tool at the wall (s)
  release_start: 50  # force and K_f start ramping to zero (s)
  release_end: 55  # full motion control from here; the tool then backs off (s)
  contact_depth: 0  # y reference in contact: tool surface this far beyond the relaxed wall face (m)
  force_times: [20, 30, 40]  # start of each constant-force segment (s)
  force_levels: [5, 10, 5]  # normal force on the wall in each segment (N)
  force_ramp: 0  # each change of the desired force ramps linearly over this time; 0: steps (s)
  K_f: [0, 5, 0, 0, 0, 0]  # force gains in motion/force mode, per axis of {I} (-)
  wipe_center: 0.8  # z centre of the wiping sinusoid (m)
  wipe_amplitude: 0.1  # amplitude of the wiping sinusoid in z (m)
  wipe_period: 16  # period of the wiping sinusoid (s)
task_control:  # the task-space controllers C1-C4
  K_d: [200, 200, 200, 20, 20, 20]  # task stiffness (N/m x3, N m/rad x3)
  D_d: [2, 2, 2, 1, 1, 1]  # task damping (N s/m x3, N m s/rad x3)
  G_f2:  # feedback UDE low-pass per task axis (C1-C3)
    - {num: [6], den: [1, 6]}
    - {num: [6], den: [1, 6]}
    - {num: [6], den: [1, 6]}
    - {num: [3], den: [1, 3]}
    - {num: [3], den: [1, 3]}
    - {num: [3], den: [1, 3]}
  G_f1:  # extended UDE unit-DC low-pass per task axis (C1)
    - {num: [36], den: [1, 8.485, 36]}
    - {num: [36], den: [1, 8.485, 36]}
    - {num: [36], den: [1, 8.485, 36]}
    - {num: [36], den: [1, 8.485, 36]}
    - {num: [36], den: [1, 8.485, 36]}
    - {num: [36], den: [1, 8.485, 36]}
  G_f1_factor: 1  # gain on the s G_f1 branch: 1 = theory, 3 = the paper's printed filter (-)
  G_f2_bandwidth_scale: 1  # multiplies the bandwidth of every G_f2: G_f2(s) becomes G_f2(s / scale) (-)
  G_f1_bandwidth_scale: 1  # multiplies the bandwidth of every G_f1: G_f1(s) becomes G_f1(s / scale) (-)
  ude_filter_input: "product"  # what the UDE filters: product (M0 x_dot, M0 v, C0 v: the paper's) or velocity (x_dot and v, then times M0 and C0 of the moment)
  discretization: "tustin"  # continuous-to-discrete method of every filter
  base_acceleration: "odometry"  # C1_full's base acceleration: odometry (through s G_f1) or imu (the accelerometer)
  dls_threshold: 0.01  # singular value of J_hat below which damped least squares starts (-)
  dls_damping: 0.05  # damping of the least squares at a singularity (-)
metrics:  # how a run is scored
  steady_fraction: 0.5  # fraction at the end of each constant-force segment that counts as steady (-)
  final_window: 5  # the steady-state motion error is the mean error over this last part of the run (s)
  runaway_error: 0.5  # a tool this far from its reference ends the run as diverged (m)
  min_coverage: 0.95  # a metric whose window the run recorded less of than this fraction is null (-)
  settling_time: 2  # left out of the tracking metrics after contact onset and each force step, after the step's ramp (s)
  settling_band: 1  # the force has settled once |f - f_d| stays within this (N)
  saturation_time: 0.1  # the run is degraded when a joint torque sits at its limit longer than this (s)
  joint_speed_limits: [3.141592653589793, 3.141592653589793, 3.141592653589793, 3.141592653589793, 3.141592653589793, 3.141592653589793]  # rated maximum speed of each arm joint; faster degrades the run (rad/s)
  contact_loss_time: 0.1  # the run is degraded when the tool is off the wall longer than this in the force segments, settling excluded (s)
  force_peak_factor: 3  # the run is degraded when the normal force in the force segments, settling excluded, exceeds this times the largest desired force (-)
  link_wall_force: 0  # the run is degraded when a link of the arm (not the tool) pushes on the wall harder than this, a force the flange sensor does not measure (N)
  tool_penetration_limit: 1  # the run is degraded when the tool's sphere sinks into the wall deeper than this times its radius, beyond the range of the contact law (-)
output:  # what a run records
  record_period: 0.008  # time between rows of timeseries.csv (s)
admittance:  # admittance control (controller admittance)
  stiffness: [200, 200, 200, 20, 20, 20]  # admittance spring per axis (N/m x3, N m/rad x3)
  mass: [8, 8, 8, 0.8, 0.8, 0.8]  # admittance mass per axis (kg x3, kg m^2 x3)
  damping_ratio: [1, 1, 1, 1, 1, 1]  # damping = damping_ratio 2 sqrt(mass stiffness) on a free axis (-)
  selected_axes: [1, 1, 1, 1, 1, 1]  # weight of the measured wrench on each free axis: 1 selects, 0 ignores (-)
  force_damping: [180, 180, 180, 8, 8, 8]  # damping on a force-controlled axis (N s/m x3, N m s/rad x3)
  ft_filter_coefficient: 0.4  # exponential smoothing of the wrench: 1 = no filter (-)
  dls_threshold: 0.01  # singular value of J below which damped least squares starts (-)
  dls_damping: 0.05  # damping of the least squares at a singularity (-)
parallel_fp:  # parallel force/position control (controller parallel_fp)
  K_P: [200, 200, 200, 20, 20, 20]  # position stiffness (N/m x3, N m/rad x3)
  D: [80, 80, 80, 4, 4, 4]  # position damping (N s/m x3, N m s/rad x3)
  K_F: 5  # proportional gain of the force PI (-)
  K_I: 13  # integral gain of the force PI (1/s)
  dls_threshold: 0.01  # singular value of J below which damped least squares starts (-)
  dls_damping: 0.05  # damping of the least squares at a singularity (-)
osc_hybrid:  # operational-space hybrid control (osc_hybrid)
  motion_stiffness_task: [100, 100, 100, 100, 100, 100]  # motion stiffness per unit task mass, axes of {I} (1/s^2 x3, 1/s^2 x3)
  motion_damping_ratio_task: [1, 1, 1, 1, 1, 1]  # damping ratio of the motion control per axis (-)
  contact_wrench_stiffness_task: 5  # proportional gain of the force control (-)
  contact_wrench_integral_task: 16  # integral gain of the force control (1/s)
  contact_damping_task: 20  # velocity damping of the force-controlled axes per unit task mass (1/s)
  contact_integral_limit: 20  # bound on the force control's integral term (N; N m)
  nullspace_stiffness: 10  # posture stiffness of a redundant arm's null space per unit joint mass (1/s^2)
  nullspace_damping_ratio: 1  # damping ratio of the null-space posture control (-)
  dls_threshold: 0.01  # singular value of J Mq^-1/2 below which Lambda is damped (-)
  dls_damping: 0.05  # damping of Lambda at a singularity (-)
