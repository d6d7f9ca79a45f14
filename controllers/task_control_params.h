// The parameters of the task-space controllers C1-C4 and C1_full, section task_control of a
// scenario (paper section 4.1 defaults; docs/controllers.md).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "config/fields.h"
#include "config/param_sections.h"

namespace mmbench {

constexpr const char* kTaskControlSection = "task_control";

// A continuous transfer function num(s)/den(s), coefficients in descending powers of s.
struct TransferFunctionConfig {
  std::vector<double> num;
  std::vector<double> den;

  template <class V>
  void Visit(V& v) {
    v.Field("num", num, "numerator coefficients, highest power of s first");
    v.Field("den", den, "denominator coefficients, highest power of s first");
  }
};

// Parameters of the task-space controllers C1-C4 (paper section 4.1 defaults).
struct TaskControlConfig {
  std::array<double, 6> K_d{200.0, 200.0, 200.0, 20.0, 20.0, 20.0};  // stiffness (N/m; N m/rad)
  std::array<double, 6> D_d{2.0, 2.0, 2.0, 1.0, 1.0, 1.0};           // damping (N s/m; N m s/rad)
  // the feedback UDE's low-pass per task axis: w/(s + w), w = 6, 6, 6, 3, 3, 3 rad/s
  std::array<TransferFunctionConfig, 6> G_f2{{{{6.0}, {1.0, 6.0}},
                                              {{6.0}, {1.0, 6.0}},
                                              {{6.0}, {1.0, 6.0}},
                                              {{3.0}, {1.0, 3.0}},
                                              {{3.0}, {1.0, 3.0}},
                                              {{3.0}, {1.0, 3.0}}}};
  // the extended UDE's unit-DC-gain low-pass per axis: w_n = 6 rad/s, zeta = 0.707
  std::array<TransferFunctionConfig, 6> G_f1{{{{36.0}, {1.0, 8.485, 36.0}},
                                              {{36.0}, {1.0, 8.485, 36.0}},
                                              {{36.0}, {1.0, 8.485, 36.0}},
                                              {{36.0}, {1.0, 8.485, 36.0}},
                                              {{36.0}, {1.0, 8.485, 36.0}},
                                              {{36.0}, {1.0, 8.485, 36.0}}}};
  // gain on the s G_f1 branch: 1 is the theory's filter, 3 the paper's printed 108 s/(...)
  double G_f1_factor = 1.0;
  // bandwidth multipliers: G(s) becomes G(s / scale), every pole and zero times scale
  double G_f2_bandwidth_scale = 1.0;
  double G_f1_bandwidth_scale = 1.0;
  // what the UDE filters (C1-C3, C1_full): the products M0 x_dot, M0 v, C0 v as the paper prints
  // them, or the velocities x_dot, v, then times M0 and C0 of the moment (docs/controllers.md)
  std::string ude_filter_input = "product";  // product | velocity
  std::string discretization = "tustin";     // tustin | zoh
  // C1_full's base acceleration: odometry through s G_f1, or the base IMU's accelerometer (its
  // yaw acceleration from the gyro through s G_f1)
  std::string base_acceleration = "odometry";  // odometry | imu
  double dls_threshold = 0.01;  // smallest singular value of J_hat where damping starts (-)
  double dls_damping = 0.05;    // damping at a singular J_hat (-)

  template <class V>
  void Visit(V& v) {
    v.Field("K_d", K_d, "task stiffness (N/m x3, N m/rad x3)", Check::Range(0.0, 1e6));
    v.Field("D_d", D_d, "task damping (N s/m x3, N m s/rad x3)", Check::Range(0.0, 1e5));
    v.SectionArray("G_f2", G_f2, "feedback UDE low-pass per task axis (C1-C3)");
    v.SectionArray("G_f1", G_f1, "extended UDE unit-DC low-pass per task axis (C1)");
    v.Field("G_f1_factor", G_f1_factor,
            "gain on the s G_f1 branch: 1 = theory, 3 = the paper's printed filter (-)",
            Check::Range(0.0, 10.0));
    v.Field("G_f2_bandwidth_scale", G_f2_bandwidth_scale,
            "multiplies the bandwidth of every G_f2: G_f2(s) becomes G_f2(s / scale) (-)",
            Check::Range(0.01, 100.0));
    v.Field("G_f1_bandwidth_scale", G_f1_bandwidth_scale,
            "multiplies the bandwidth of every G_f1: G_f1(s) becomes G_f1(s / scale) (-)",
            Check::Range(0.01, 100.0));
    v.Field("ude_filter_input", ude_filter_input,
            "what the UDE filters: product (M0 x_dot, M0 v, C0 v: the paper's) or velocity (x_dot "
            "and v, then times M0 and C0 of the moment)",
            Check::OneOf({"product", "velocity"}));
    v.Field("discretization", discretization, "continuous-to-discrete method of every filter",
            Check::OneOf({"tustin", "zoh"}));
    v.Field("base_acceleration", base_acceleration,
            "C1_full's base acceleration: odometry (through s G_f1) or imu (the accelerometer)",
            Check::OneOf({"odometry", "imu"}));
    v.Field("dls_threshold", dls_threshold,
            "singular value of J_hat below which damped least squares starts (-)",
            Check::Range(0.0, 1.0));
    v.Field("dls_damping", dls_damping, "damping of the least squares at a singularity (-)",
            Check::Range(0.0, 1.0));
  }

  // every filter discretizes at the control period: proper, stable, well formed
  std::vector<ParamProblem> CrossCheck(const SectionFacts& facts) const;
};

// The section of a scenario's controller_sections.
inline TaskControlConfig& TaskControlOf(ParamSections& p) {
  return p.Get<TaskControlConfig>(kTaskControlSection);
}
inline const TaskControlConfig& TaskControlOf(const ParamSections& p) {
  return p.Get<TaskControlConfig>(kTaskControlSection);
}

}  // namespace mmbench
