// Gains fitted to an imported arm from its nominal model at the start configuration: the
// joint-PD hold (also the null-space term of an arm of more than six joints) and the task-space
// controllers' stiffness and damping (docs/robot_import.md#gains).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace mmbench {

// The joint-PD hold: per joint, kp = m wn^2 and kd = 2 zeta wn m with m = 1 / (M^-1)_ii, M the
// nominal joint-space inertia at q0 (armature included): the inertia the joint meets when the
// others give way, never more than M_ii. Each joint is then critically damped at wn or faster,
// well below the control rate (wn T = 0.16 at 125 Hz); M_ii itself can be far more than an arm
// with parallel axes (the UR5e's at zeros) lets one joint see, and its gains shake such an arm
// apart at 125 Hz. Rounded to 4 digits, clipped to the scenario's ranges of kp and kd.
inline constexpr double kHoldNaturalFrequency = 20.0;  // wn (rad/s)
inline constexpr double kHoldDampingRatio = 1.0;       // zeta (-)

void HoldGains(const std::string& nominal_urdf, const std::string& root_link,
               const std::vector<double>& q0, double armature, std::vector<double>& kp,
               std::vector<double>& kd);

// The diagonal of the task-space inertia Lambda = (J M^-1 J^T)^-1 of a nominal model at q (J the
// tool's Jacobian in the mount {A}, M the joint-space inertia with `armature` on every joint):
// the inertia the task-space controllers' stiffness and damping act on, per axis (kg; kg m^2).
std::array<double, 6> TaskInertia(const std::string& nominal_urdf, const std::string& root_link,
                                  const std::vector<double>& q, double armature);

// The task-space gains fitted to an arm, per axis i: the reference arm's natural frequency
// sqrt(K_i / Lambda_i) kept, so K_i = K_ref,i r_i with r_i = Lambda_ii / Lambda_ref,ii, and the
// damping D_i = 2 zeta sqrt(K_i Lambda_ii) at kTaskDampingRatio. Rounded to 4 digits, clipped
// to the scenario's ranges.
//
// zeta = 1/sqrt(2) is the least damping at which the impedance Lambda s^2 + D s + K gives way to
// a force at any frequency by no more than to a steady one (|K / (K - Lambda w^2 + j D w)| <= 1
// for every w): the base's shaking and the wipe's reversals are not amplified at a resonance.
// The paper's gains on the UR5e have 0.024 on x, y and z, at which a velocity step overshoots
// by 93 %; an arm near its rated speeds cannot follow that (docs/robot_import.md#gains).
inline constexpr double kTaskDampingRatio = 0.70710678118654752;

struct TaskGains {
  std::array<double, 6> K_d{}, D_d{};
  std::array<double, 6> lambda{}, lambda_ref{};  // the diagonals of the arm's and reference's
};
TaskGains FitTaskGains(const std::array<double, 6>& K_ref, const std::array<double, 6>& lambda_ref,
                       const std::array<double, 6>& lambda);

}  // namespace mmbench
