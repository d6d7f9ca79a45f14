// Admittance control as ros2_controllers' admittance_controller defines it: a mass-spring-
// damper driven by the measured wrench (the tool's weight taken off, exponentially smoothed,
// weighted per axis) moves a compliant reference away from the task's, and an inner joint-space
// loop tracks that reference. Per task axis i of {I}, at each control tick (period T):
//
//   w      <- a f_e + (1 - a) w                       the F/T filter (f_e: the environment's
//                                                     wrench on the tool)
//   free axis:  F_i = s_i w_i,          M_i xdd_i = F_i - D_i xd_i - K_i x_i,
//               D_i = zeta_i 2 sqrt(M_i K_i)
//   force axis (K_f,i != 0): F_i = w_i + f_d,i, M_i xdd_i = F_i - D_f,i xd_i
//                                        (the force error: no spring, so it settles at f_d)
//   xd <- xd + T xdd,  x <- x + T xd                  semi-implicit Euler, as ros2's
//
// The compliant reference is the task's displaced by x (its orientation turned by the
// rotation vector x_w), moving with xd and xdd, taken relative to the moving mount {A} as C4
// takes its reference. The inner loop, in {A}, with J^# the damped inverse of the tool
// Jacobian (the dynamically consistent one for n > 6 joints) and e = [p - p_c; Log(R R_c^T)]:
//
//   qdd_c = J^# (xdd_c - J_dot q_dot),  theta = Mq qdd_c + Cq q_dot + Gq
//           - K_p J^# e - K_d J^# (J q_dot - xd_c)        joint PD (joint_pd's gains)
//   tau   = clip(theta)                                   6 joints
//   tau   = clip(J^T J^#T theta + N^T tau_0)              n > 6: the posture in the null space,
//                                                         as C1-C4 hold it
#pragma once

#include <Eigen/Core>
#include <optional>
#include <variant>

#include "controllers/admittance_params.h"
#include "controllers/controller.h"
#include "controllers/joint_pd_params.h"
#include "controllers/task_space.h"

namespace mmbench {

// Every term of one update, for an arm of N joints (Eigen::Dynamic: any number).
template <int N>
struct AdmittanceTermsOf {
  Vector6 f_e = Vector6::Zero();  // the environment's wrench on the tool, in {I}
  Vector6 w = Vector6::Zero();    // it filtered
  Vector6 F = Vector6::Zero();    // the admittance's input per axis, in {I}
  Vector6 x = Vector6::Zero(), xd = Vector6::Zero(), xdd = Vector6::Zero();  // its state, {I}
  Vector6 e = Vector6::Zero();  // pose error from the compliant reference, in {A}
  Vector6 xd_c = Vector6::Zero(), xdd_c = Vector6::Zero();  // compliant twist, acceleration, {A}
  Eigen::Matrix<double, N, 1> qdd_c =
      Eigen::Matrix<double, N, 1>::Zero(N == Eigen::Dynamic ? 0 : N);
  Eigen::Matrix<double, N, 1> theta = qdd_c;  // the inner loop's joint torque
};

class AdmittanceController final : public Controller {
 public:
  // `inner`: the inner loop's joint PD gains (and the posture's of an arm of more than six)
  AdmittanceController(const AdmittanceConfig& config, const JointPdConfig& inner);

  void Configure(const ControllerContext& context) override;
  void Reset(const MeasuredState& state) override;
  void Update(const MeasuredState& state, const TaskReference& reference,
              Eigen::VectorXd& tau) noexcept override;

  // the terms of the last update on a 6-joint arm (std::bad_variant_access on another)
  const AdmittanceTermsOf<6>& terms() const { return std::get<AdmittanceTermsOf<6>>(last_); }

 private:
  template <int N>
  void UpdateOf(const MeasuredState& state, const TaskReference& reference, Eigen::VectorXd& tau,
                AdmittanceTermsOf<N>& t) noexcept;

  AdmittanceConfig config_;
  JointPdConfig inner_;
  ControllerContext context_;
  std::optional<NominalDynamics> dynamics_;
  NominalTerms terms_;
  Vector6 M_, K_, D_, D_f_, s_;
  Eigen::VectorXd kp_, kd_;
  Vector6 w_ = Vector6::Zero(), x_ = Vector6::Zero(), xd_ = Vector6::Zero();
  std::variant<AdmittanceTermsOf<6>, AdmittanceTermsOf<7>, AdmittanceTermsOf<Eigen::Dynamic>> last_;
};

}  // namespace mmbench
