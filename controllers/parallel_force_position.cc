#include "controllers/parallel_force_position.h"

#include <stdexcept>
#include <string>

namespace mmbench {

ParallelForcePositionController::ParallelForcePositionController(const ParallelFpConfig& config,
                                                                 const JointPdConfig& null_space)
    : config_(config), null_space_(null_space) {}

void ParallelForcePositionController::Configure(const ControllerContext& context) {
  const int n = context.model->dof();
  CheckTaskArm(n, null_space_, n > 6, "parallel_fp", "null-space");
  context_ = context;
  K_P_ = Eigen::Map<const Vector6>(config_.K_P.data());
  D_ = Eigen::Map<const Vector6>(config_.D.data());
  if (n > 6) {
    kp_null_ = Eigen::Map<const Eigen::VectorXd>(null_space_.kp.data(), n);
    kd_null_ = Eigen::Map<const Eigen::VectorXd>(null_space_.kd.data(), n);
  }
  dynamics_.emplace(*context.model);
  terms_.Resize(n);
}

void ParallelForcePositionController::Reset(const MeasuredState&) {
  z_.setZero();
  t_ = ParallelFpTerms();
}

void ParallelForcePositionController::Update(const MeasuredState& state, const TaskReference& ref,
                                             Eigen::VectorXd& tau) noexcept {
  switch (context_.model->dof()) {
    case 6:
      return UpdateOf<6>(state, ref, tau);
    case 7:
      return UpdateOf<7>(state, ref, tau);
    default:
      return UpdateOf<Eigen::Dynamic>(state, ref, tau);
  }
}

template <int N>
void ParallelForcePositionController::UpdateOf(const MeasuredState& state, const TaskReference& ref,
                                               Eigen::VectorXd& tau) noexcept {
  using VectorN = Eigen::Matrix<double, N, 1>;
  dynamics_->Compute(state.q, state.qd, terms_);
  const FixedNominalTerms<N> fixed(terms_, state.qd);
  const auto& [qd, G_q, M_q, C_q, J, J_dot] = fixed;
  const Eigen::Isometry3d X_IA = state.base.X_IB * context_.X_BA;
  const Eigen::Matrix3d R_AI = X_IA.linear().transpose();
  const Eigen::Matrix3d R_AT = terms_.X_AT.linear();
  const Matrix6 B_AI = BlockRotation(R_AI);

  // nominal task-space model
  const Eigen::Matrix<double, N, 6> jinv =
      TaskInverse<N>(J, M_q, config_.dls_threshold, config_.dls_damping);
  t_.M0 = jinv.transpose() * M_q * jinv;
  t_.C0 = jinv.transpose() * (C_q - M_q * jinv * J_dot) * jinv;
  t_.G0 = jinv.transpose() * G_q;

  // the reference relative to the moving mount, and the errors, in {A}
  const RelativeReference relative = RelativeToMount(ref, state.base, X_IA);
  const Vector6 xd_d = B_AI * relative.V, xdd_d = B_AI * relative.A;
  t_.e.head<3>() = terms_.X_AT.translation() - R_AI * relative.p;
  const Eigen::AngleAxisd e_r(R_AT * (R_AI * ref.R).transpose());
  t_.e.tail<3>() = e_r.angle() * e_r.axis();
  t_.e_dot = J * qd - xd_d;

  // the force PI on the force-controlled axes, in {I}
  t_.f_e = EnvironmentWrench(state.F_S, R_AT, R_AI, context_.tool_mass, context_.p_TS);
  const Vector6 f_e_I = B_AI.transpose() * t_.f_e;
  for (int i = 0; i < 6; ++i) {
    const bool force = ref.K_f(i) != 0.0;
    t_.e_f(i) = force ? ref.f(i) + f_e_I(i) : 0.0;
    z_(i) = force ? z_(i) + context_.period * t_.e_f(i) : 0.0;
  }
  t_.z = z_;
  t_.f_F = config_.K_F * t_.e_f + config_.K_I * z_;

  // the impedance, the force loop's wrench, and inverse dynamics with the contact compensated
  t_.f = t_.M0 * xdd_d - D_.cwiseProduct(t_.e_dot) - K_P_.cwiseProduct(t_.e) + B_AI * t_.f_F +
         t_.C0 * xd_d + t_.G0 - t_.f_e;
  if constexpr (N == 6) {
    tau = (J.transpose() * t_.f).cwiseMax(-context_.torque_limit).cwiseMin(context_.torque_limit);
  } else {
    const VectorN tau_task =
        J.transpose() * t_.f +
        NullSpaceTorque<N>(J, jinv, C_q, G_q, qd, state.q, context_.q_initial, kp_null_, kd_null_);
    tau = tau_task.cwiseMax(-context_.torque_limit).cwiseMin(context_.torque_limit);
  }
}

}  // namespace mmbench
