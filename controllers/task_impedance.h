// The four task-space controllers of the paper's ablation, each one change away from the next.
// In the controller's frame F, with e = x - x_d, e_f = f_e - f_e,d and the nominal task-space
// model M0 = J^-T Mq J^-1, C0 = J^-T (Cq - Mq J^-1 Jdot) J^-1, G0 = J^-T Gq (eq. dynamics2.5):
//
//   u  = M0 xdd_d - (D_d e_dot + K_d e - K_f e_f)          impedance, eq. (impedancemodel)
//   C4: f = u + C0 xd_d + G0 - f_e                          F = {A}, x_dot = J qd, the
//                                                           reference relative to the mount
//   C3: f = u - s_hat + C0 xd_d + G0 - f_e                  + UDE, eqs. (muuhat), (f_UDE)
//       s_hat(k) = [s G_f2](M0 x_dot)(k-1) - [G_f2](f_fb)(k-1)
//   C2: as C3 with F = {I}, x_dot = eta_dot + J_hat qd + d  eqs. (kine7), (dynamics3)
//   C1: as C2 minus mu_c_hat = c [s G_f1](M0 v) + [G_f1](C0 v), v = eta_dot + d,
//       c = G_f1_factor                                     eq. (f_ff)
//   C1_full: as C1 with mu_c_hat the net coupling (model/base_reaction.h) at the base twist and
//       acceleration estimated as [G_f1] and [s G_f1] of the odometry twist
//   With ude_filter_input velocity, every filter takes the velocity and M0 or C0 multiplies its
//   output: M0 [s G_f2](x_dot), c M0 [s G_f1](v) + C0 [G_f1](v).
//   tau = J^T f, clipped to the actuator limits. An arm of n > 6 joints takes J^-1 as the
//   dynamically consistent inverse J_bar = Mq^-1 J^T (J Mq^-1 J^T)^-1 and adds a joint PD
//   towards its start configuration in the null space of the task:
//   tau = J^T f + (I - J^T J_bar^T) (Cq qd + Gq + Kp (q_0 - q) - Kd qd).
//
// f_fb is the feedback part f - (C0 xd_d + G0 - f_e [- mu_c_hat]) as applied after the torque
// limits, so the UDE does not wind up. docs/controllers.md gives every term and its equation.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "controllers/controller.h"
#include "controllers/filters.h"
#include "controllers/joint_pd_params.h"
#include "controllers/task_control_params.h"
#include "controllers/task_space.h"
#include "model/base_reaction.h"

namespace mmbench {

// Which of the paper's ingredients a controller has.
struct TaskControllerVariant {
  bool ude = false;             // C3, C2, C1: the feedback UDE G_f2
  bool coupling_model = false;  // C2, C1: errors in {I}, eq. (kine7), the base's rotation in J_hat
  bool extended_ude = false;    // C1: the coupling predicted from the base twist, feedforward
  bool net_coupling = false;    // C1_full: that prediction the net coupling, not the paper's mu_c
};

// Every intermediate term of one update, in the controller's frame F, for an arm of N joints
// (Eigen::Dynamic: any number) (docs/controllers.md).
template <int N>
struct TaskTermsOf {
  // tool Jacobian and its derivative; nominal task-space inertia, Coriolis matrix and gravity
  Eigen::Matrix<double, 6, N> J = Eigen::Matrix<double, 6, N>::Zero(6, N == Eigen::Dynamic ? 0 : N);
  Eigen::Matrix<double, 6, N> J_dot = J;
  Matrix6 M0 = Matrix6::Zero(), C0 = Matrix6::Zero();
  Vector6 G0 = Vector6::Zero();
  Vector6 x_dot = Vector6::Zero();                       // measured tool twist
  Vector6 e = Vector6::Zero(), e_dot = Vector6::Zero();  // pose and twist errors
  Vector6 f_e = Vector6::Zero();       // the environment's wrench on the tool (flange sensor)
  Vector6 u = Vector6::Zero();         // impedance law
  Vector6 mu_c_hat = Vector6::Zero();  // predicted base coupling (zero but for C1, C1_full)
  Vector6 f_ff = Vector6::Zero();      // model feedforward, the coupling prediction taken off
  Vector6 s_hat = Vector6::Zero();     // feedback UDE estimate applied (the previous update's)
  Vector6 f = Vector6::Zero();         // commanded task wrench, before the torque limits
  Vector6 f_fb = Vector6::Zero();      // feedback part of the wrench the limited torques apply
};
using TaskTerms = TaskTermsOf<6>;

class TaskImpedanceController final : public Controller {
 public:
  // `null_space`: the joint PD towards the start configuration that an arm of more than six
  // joints follows in the task's null space (joint_pd's gains)
  TaskImpedanceController(const TaskControlConfig& config, TaskControllerVariant variant,
                          const JointPdConfig& null_space = {});

  void Configure(const ControllerContext& context) override;
  void Reset(const MeasuredState& state) override;
  void Update(const MeasuredState& state, const TaskReference& reference,
              Eigen::VectorXd& tau) noexcept override;

  // the terms of the last update, on a 6-joint arm (std::bad_variant_access on another)
  const TaskTerms& terms() const { return std::get<TaskTerms>(last_); }
  // the coupling predicted at the last update (zero but for C1, C1_full), in the controller's
  // frame
  const Vector6& coupling_estimate() const;
  // the feedback UDE's lumped uncertainty estimated at the last update, applied at the next one
  // (zero without UDE), in the controller's frame
  const Vector6& uncertainty_estimate() const { return s_hat_; }

 private:
  template <int N>
  void UpdateOf(const MeasuredState& state, const TaskReference& reference, Eigen::VectorXd& tau,
                TaskTermsOf<N>& t) noexcept;

  TaskControlConfig config_;
  TaskControllerVariant variant_;
  JointPdConfig null_space_;
  ControllerContext context_;
  std::optional<NominalDynamics> dynamics_;
  NominalTerms terms_;
  CouplingTerms coupling_;
  Vector6 K_d_, D_d_;
  Eigen::VectorXd kp_null_, kd_null_;
  FilterBank6 s_gf2_, gf2_, s_gf1_, gf1_;
  std::unique_ptr<BaseReaction> reaction_;  // C1_full
  Eigen::VectorXd tau_c_;
  bool imu_ = false;              // C1_full's base acceleration from the base IMU
  bool filter_velocity_ = false;  // ude_filter_input velocity: M0 [s G](x_dot), not [s G](M0 x_dot)
  // fixed sizes for six and seven joints: their updates never touch the heap
  std::variant<TaskTermsOf<6>, TaskTermsOf<7>, TaskTermsOf<Eigen::Dynamic>> last_;
  Vector6 s_hat_ = Vector6::Zero();
};

}  // namespace mmbench
