// Operational-space hybrid force/motion control (Khatib, "A unified approach for motion and
// force control of robot manipulators: the operational space formulation", IEEE J. Robotics and
// Automation 3(1), 1987), with the parameters of Isaac Lab's OperationalSpaceController. In the
// inertial frame {I}, with the selection Omega_bar = diag(K_f,i != 0) of the reference's force
// axes and Omega = I - Omega_bar:
//
//   Lambda  = (J Mq^-1 J^T)^-1                        task-space mass (damped near singularities)
//   a*      = Omega (xdd_d - K e - D e_dot) - Omega_bar K_vf x_dot
//   f_force = Omega_bar (f_d + k_p e_f + k_i int e_f),  e_f = f_d - f_c (f_c: the tool's wrench
//                                                       on the environment, from the F/T sensor)
//   F       = Lambda (a* - J_dot q_dot) + f_force
//   tau     = J^T F + Cq q_dot + Gq [+ N^T Mq (K_n (q_0 - q) - D_n q_dot), n > 6]
//   N^T     = I - J^T J_bar^T,  J_bar = Mq^-1 J^T Lambda (the dynamically consistent inverse)
//
// clipped to the actuator limits. docs/controllers.md gives every term and the defaults' rule.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <variant>

#include "controllers/controller.h"
#include "controllers/osc_hybrid_params.h"

namespace mmbench {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

// Every term of one update, in {I}, for an arm of N joints (Eigen::Dynamic: any number).
template <int N>
struct OscTermsOf {
  // the tool's Jacobian in {I} and its derivative; the task-space mass
  Eigen::Matrix<double, 6, N> J = Eigen::Matrix<double, 6, N>::Zero(6, N == Eigen::Dynamic ? 0 : N);
  Eigen::Matrix<double, 6, N> J_dot = J;
  Matrix6 Lambda = Matrix6::Zero();
  Vector6 x_dot = Vector6::Zero();                       // tool twist in {I}
  Vector6 e = Vector6::Zero(), e_dot = Vector6::Zero();  // pose and twist errors
  Vector6 force_axes = Vector6::Zero();                  // Omega_bar's diagonal: 1 force, 0 motion
  Vector6 f_c = Vector6::Zero();         // the tool's wrench on the environment (flange sensor)
  Vector6 e_f = Vector6::Zero();         // f_d - f_c on the force axes, else 0
  Vector6 a = Vector6::Zero();           // a*: the decoupled unit-mass command
  Vector6 f_integral = Vector6::Zero();  // k_i int e_f, bounded
  Vector6 f_motion = Vector6::Zero();    // Lambda (a* - J_dot q_dot)
  Vector6 f_force = Vector6::Zero();     // the force control's wrench
  Vector6 F = Vector6::Zero();           // f_motion + f_force
  Eigen::Matrix<double, N, 1> tau_null =
      Eigen::Matrix<double, N, 1>::Zero(N == Eigen::Dynamic ? 0 : N);  // null-space torque
};
using OscTerms = OscTermsOf<6>;

class OscHybridController final : public Controller {
 public:
  explicit OscHybridController(const OscHybridConfig& config);

  void Configure(const ControllerContext& context) override;
  void Reset(const MeasuredState& state) override;
  void Update(const MeasuredState& state, const TaskReference& reference,
              Eigen::VectorXd& tau) noexcept override;

  // the terms of the last update on an arm of N joints (std::bad_variant_access on another)
  template <int N>
  const OscTermsOf<N>& terms() const {
    return std::get<OscTermsOf<N>>(last_);
  }

 private:
  template <int N>
  void UpdateOf(const MeasuredState& state, const TaskReference& reference, Eigen::VectorXd& tau,
                OscTermsOf<N>& t) noexcept;

  OscHybridConfig config_;
  ControllerContext context_;
  std::optional<NominalDynamics> dynamics_;
  NominalTerms terms_;
  CouplingTerms coupling_;
  Vector6 K_, D_;
  Vector6 integral_ = Vector6::Zero();  // k_i int e_f, per axis of {I}
  // fixed sizes for six and seven joints: their updates never touch the heap
  std::variant<OscTermsOf<6>, OscTermsOf<7>, OscTermsOf<Eigen::Dynamic>> last_;
};

}  // namespace mmbench
