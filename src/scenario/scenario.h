// The scenario: every number a run uses, with its unit, default and admissible range. One field
// list (the Visit methods) serves loading, validation and the resolved copy a run writes.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "config/fields.h"

namespace mmbench {

using Vec6 = std::array<double, 6>;

struct PhysicsConfig {
  double timestep = 0.001;  // physics step (s)

  template <class V>
  void Visit(V& v) {
    v.Field("timestep", timestep, "physics time step (s)", Check::Range(1e-5, 0.01));
  }
};

struct ControlConfig {
  double period = 0.008;                // control period, a multiple of the physics step (s)
  std::string controller = "joint_pd";  // controller id

  template <class V>
  void Visit(V& v) {
    v.Field("period", period, "control period, a whole number of physics steps (s)",
            Check::Range(1e-4, 1.0));
    v.Field("controller", controller, "controller id (mmbench run --help lists them)");
  }
};

struct RobotConfig {
  std::string scene;         // MJCF of the simulated truth; relative paths: from the scenario
  std::string nominal_urdf;  // URDF of the controllers' nominal model
  // start configuration (rad): inverse kinematics of the tool centre at (0.2, 0.4, 0.45) m in
  // the arm's mount frame, tool z along +y (shared/FACTS.md section 1)
  Vec6 initial_q{0.6051, -1.5177, 2.1652, 2.4940, -0.6051, 0.0};
  double tool_extra_mass = 0.0;  // unmodelled payload added to the plant's tool (kg)

  template <class V>
  void Visit(V& v) {
    v.Field("scene", scene, "MJCF scene of the plant; relative to the scenario file");
    v.Field("nominal_urdf", nominal_urdf,
            "URDF of the nominal model; relative to the scenario file");
    v.Field("initial_q", initial_q, "initial arm joint angles (rad)", Check::Range(-6.3, 6.3));
    v.Field("tool_extra_mass", tool_extra_mass,
            "payload added to the plant's tool, unknown to the controllers (kg)",
            Check::Range(0.0, 5.0));
  }
};

struct NominalConfig {
  double mass_scale = 1.0;    // scales every nominal link mass and inertia (-)
  double payload_mass = 0.0;  // point mass the nominal model adds at the tool point (kg)
  Vec6 armature{};            // nominal rotor inertia per joint (kg m^2)

  template <class V>
  void Visit(V& v) {
    v.Field("mass_scale", mass_scale, "scale of every nominal link mass and inertia (-)",
            Check::Range(0.1, 10.0));
    v.Field("payload_mass", payload_mass, "point mass the nominal model adds at the tool (kg)",
            Check::Range(0.0, 5.0));
    v.Field("armature", armature, "nominal rotor inertia per joint (kg m^2)",
            Check::Range(0.0, 10.0));
  }
};

// The base's commanded planar velocity in the world frame {I}: a forward drive along x that
// starts at start_time and ramps at forward_accel, plus optional sinusoids of lateral position
// and yaw (their derivatives are commanded).
struct BaseMotionConfig {
  double start_time = 10.0;        // s
  double forward_speed = 0.0;      // m/s
  double forward_accel = 2.0;      // ramp to forward_speed (m/s^2); MiR-100 limit
  double lateral_amplitude = 0.0;  // m
  double lateral_period = 8.0;     // s
  double yaw_amplitude = 0.0;      // rad
  double yaw_period = 8.0;         // s

  template <class V>
  void Visit(V& v) {
    v.Field("start_time", start_time, "time the base starts moving (s)", Check::AtLeast(0.0));
    v.Field("forward_speed", forward_speed, "forward (world x) speed (m/s)",
            Check::Range(-1.0, 1.0));
    v.Field("forward_accel", forward_accel, "acceleration of the forward ramp (m/s^2)",
            Check::Range(0.01, 2.0));
    v.Field("lateral_amplitude", lateral_amplitude,
            "amplitude of the lateral (world y) position sinusoid (m)", Check::Range(0.0, 0.5));
    v.Field("lateral_period", lateral_period, "period of the lateral sinusoid (s)",
            Check::Range(0.5, 1000.0));
    v.Field("yaw_amplitude", yaw_amplitude, "amplitude of the yaw sinusoid (rad)",
            Check::Range(0.0, 0.5));
    v.Field("yaw_period", yaw_period, "period of the yaw sinusoid (s)", Check::Range(0.5, 1000.0));
  }
};

struct BaseConfig {
  double kv_linear = 4000.0;  // velocity-tracking gain of the x and y drives (N s/m)
  double kv_yaw = 400.0;      // velocity-tracking gain of the yaw drive (N m s/rad)
  BaseMotionConfig motion;

  template <class V>
  void Visit(V& v) {
    v.Field("kv_linear", kv_linear, "velocity gain of the x/y drives (N s/m)",
            Check::Range(1.0, 1e5));
    v.Field("kv_yaw", kv_yaw, "velocity gain of the yaw drive (N m s/rad)", Check::Range(0.1, 1e4));
    v.Section("motion", motion, "commanded base velocity");
  }
};

struct WallConfig {
  double stiffness = 5000.0;  // spring of the wall along its normal (N/m)
  double damping = 50.0;      // damper of the wall along its normal (N s/m)
  double friction = 0.2;      // tool-wall Coulomb friction coefficient (-)
  double face_y = 0.8;        // world y of the relaxed contact face (m)
  double plate_mass = 1.0;    // mass of the moving wall plate (kg)

  template <class V>
  void Visit(V& v) {
    v.Field("stiffness", stiffness, "wall stiffness along its normal (N/m)",
            Check::Range(1.0, 1e7));
    v.Field("damping", damping, "wall damping along its normal (N s/m)", Check::Range(0.0, 1e5));
    v.Field("friction", friction, "tool-wall friction coefficient (-)", Check::Range(0.0, 2.0));
    v.Field("face_y", face_y, "world y of the relaxed wall face (m)", Check::Range(0.3, 2.0));
    v.Field("plate_mass", plate_mass, "mass of the wall plate on its spring (kg)",
            Check::Range(0.01, 100.0));
  }
};

// Zero-mean Gaussian noise on what the controllers measure (standard deviations).
struct SensorConfig {
  double ft_force_noise = 0.0;       // flange force (N)
  double ft_torque_noise = 0.0;      // flange torque (N m)
  double odom_position_noise = 0.0;  // base position (m)
  double odom_yaw_noise = 0.0;       // base yaw (rad)
  double odom_linear_noise = 0.0;    // base linear velocity (m/s)
  double odom_angular_noise = 0.0;   // base yaw rate (rad/s)

  template <class V>
  void Visit(V& v) {
    const Check c = Check::Range(0.0, 100.0);
    v.Field("ft_force_noise", ft_force_noise, "std of the flange force noise (N)", c);
    v.Field("ft_torque_noise", ft_torque_noise, "std of the flange torque noise (N m)", c);
    v.Field("odom_position_noise", odom_position_noise, "std of the base position noise (m)", c);
    v.Field("odom_yaw_noise", odom_yaw_noise, "std of the base yaw noise (rad)", c);
    v.Field("odom_linear_noise", odom_linear_noise, "std of the base velocity noise (m/s)", c);
    v.Field("odom_angular_noise", odom_angular_noise, "std of the base yaw-rate noise (rad/s)", c);
  }
};

// Joint-space PD about the initial configuration, with nominal gravity compensation.
struct JointPdConfig {
  Vec6 kp{2000.0, 2000.0, 1000.0, 200.0, 200.0, 100.0};  // N m/rad
  Vec6 kd{80.0, 80.0, 40.0, 8.0, 8.0, 4.0};              // N m s/rad

  template <class V>
  void Visit(V& v) {
    v.Field("kp", kp, "joint stiffness (N m/rad)", Check::Range(0.0, 1e5));
    v.Field("kd", kd, "joint damping (N m s/rad)", Check::Range(0.0, 1e4));
  }
};

struct OutputConfig {
  double record_period = 0.008;  // time between recorded rows (s)

  template <class V>
  void Visit(V& v) {
    v.Field("record_period", record_period, "time between rows of timeseries.csv (s)",
            Check::Range(1e-4, 10.0));
  }
};

struct Scenario {
  std::string name = "unnamed";
  std::string description;
  double duration = 5.0;   // s
  std::uint64_t seed = 1;  // seeds every random source of the run
  PhysicsConfig physics;
  ControlConfig control;
  RobotConfig robot;
  NominalConfig nominal;
  BaseConfig base;
  WallConfig wall;
  SensorConfig sensors;
  JointPdConfig joint_pd;
  OutputConfig output;

  template <class V>
  void Visit(V& v) {
    v.Field("name", name, "scenario name");
    v.Field("description", description, "what the scenario is for");
    v.Field("duration", duration, "simulated time (s)", Check::Range(0.001, 3600.0));
    v.Field("seed", seed, "seed of every random source (noise, random base motion)");
    v.Section("physics", physics, "the plant's integration");
    v.Section("control", control, "the control loop");
    v.Section("robot", robot, "the simulated robot");
    v.Section("nominal", nominal, "the controllers' nominal model");
    v.Section("base", base, "the mobile base");
    v.Section("wall", wall, "the compliant wall");
    v.Section("sensors", sensors, "measurement noise");
    v.Section("joint_pd", joint_pd, "joint PD hold (controller joint_pd)");
    v.Section("output", output, "what a run records");
  }
};

}  // namespace mmbench
