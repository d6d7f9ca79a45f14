#include "controllers/admittance.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace mmbench {

AdmittanceController::AdmittanceController(const AdmittanceConfig& config,
                                           const JointPdConfig& inner)
    : config_(config), inner_(inner) {}

void AdmittanceController::Configure(const ControllerContext& context) {
  const int n = context.model->dof();
  CheckTaskArm(n, inner_, true, "admittance", "inner loop's");
  context_ = context;
  M_ = Eigen::Map<const Vector6>(config_.mass.data());
  K_ = Eigen::Map<const Vector6>(config_.stiffness.data());
  D_ = Eigen::Map<const Vector6>(config_.damping_ratio.data())
           .cwiseProduct(2.0 * M_.cwiseProduct(K_).cwiseSqrt());
  D_f_ = Eigen::Map<const Vector6>(config_.force_damping.data());
  s_ = Eigen::Map<const Vector6>(config_.selected_axes.data());
  kp_ = Eigen::Map<const Eigen::VectorXd>(inner_.kp.data(), n);
  kd_ = Eigen::Map<const Eigen::VectorXd>(inner_.kd.data(), n);
  dynamics_.emplace(*context.model);
  terms_.Resize(n);
  if (n == 6) {
    last_.emplace<AdmittanceTermsOf<6>>();
  } else if (n == 7) {
    last_.emplace<AdmittanceTermsOf<7>>();
  } else {
    last_.emplace<AdmittanceTermsOf<Eigen::Dynamic>>();
  }
  Reset(MeasuredState());
}

void AdmittanceController::Reset(const MeasuredState&) {
  w_.setZero();
  x_.setZero();
  xd_.setZero();
  const int n = context_.model->dof();
  std::visit(
      [n](auto& t) {
        t = std::decay_t<decltype(t)>();
        t.qdd_c.setZero(n);
        t.theta.setZero(n);
      },
      last_);
}

void AdmittanceController::Update(const MeasuredState& state, const TaskReference& ref,
                                  Eigen::VectorXd& tau) noexcept {
  std::visit([&](auto& t) { UpdateOf(state, ref, tau, t); }, last_);
}

template <int N>
void AdmittanceController::UpdateOf(const MeasuredState& state, const TaskReference& ref,
                                    Eigen::VectorXd& tau, AdmittanceTermsOf<N>& t) noexcept {
  using VectorN = Eigen::Matrix<double, N, 1>;
  dynamics_->Compute(state.q, state.qd, terms_);
  const FixedNominalTerms<N> fixed(terms_, state.qd);
  const auto& [qd, G_q, M_q, C_q, J, J_dot] = fixed;
  const Eigen::Isometry3d X_IA = state.base.X_IB * context_.X_BA;
  const Eigen::Matrix3d R_AI = X_IA.linear().transpose();
  const Eigen::Matrix3d R_IT = X_IA.linear() * terms_.X_AT.linear();

  // the measured wrench in {I}, filtered
  t.f_e = EnvironmentWrench(state.F_S, R_IT, Eigen::Matrix3d::Identity(), context_.tool_mass,
                            context_.p_TS);
  const double a = config_.ft_filter_coefficient;
  w_ = a * t.f_e + (1.0 - a) * w_;
  t.w = w_;

  // the mass-spring-damper per axis: the force error on a force-controlled axis, no spring
  const double T = context_.period;
  for (int i = 0; i < 6; ++i) {
    const bool force = ref.K_f(i) != 0.0;
    t.F(i) = force ? w_(i) + ref.f(i) : s_(i) * w_(i);
    t.xdd(i) = force ? (t.F(i) - D_f_(i) * xd_(i)) / M_(i)
                     : (t.F(i) - D_(i) * xd_(i) - K_(i) * x_(i)) / M_(i);
    xd_(i) += T * t.xdd(i);
    x_(i) += T * xd_(i);
  }
  t.x = x_;
  t.xd = xd_;

  // the compliant reference, relative to the mount, in {A}
  TaskReference c = ref;
  c.p += x_.head<3>();
  const double turn = x_.tail<3>().norm();
  if (turn > 0.0) c.R = Eigen::AngleAxisd(turn, x_.tail<3>() / turn).toRotationMatrix() * ref.R;
  c.V += xd_;
  c.A += t.xdd;
  const RelativeReference relative = RelativeToMount(c, state.base, X_IA);
  const Matrix6 B_AI = BlockRotation(R_AI);
  t.xd_c = B_AI * relative.V;
  t.xdd_c = B_AI * relative.A;
  t.e.template head<3>() = terms_.X_AT.translation() - R_AI * relative.p;
  const Eigen::AngleAxisd e_r(terms_.X_AT.linear() * (R_AI * c.R).transpose());
  t.e.template tail<3>() = e_r.angle() * e_r.axis();

  // the inner joint loop: inverse dynamics of the compliant motion and a joint PD
  const Eigen::Matrix<double, N, 6> jinv =
      TaskInverse<N>(J, M_q, config_.dls_threshold, config_.dls_damping);
  t.qdd_c = jinv * (t.xdd_c - J_dot * qd);
  t.theta = M_q * t.qdd_c + C_q * qd + G_q - kp_.cwiseProduct(VectorN(jinv * t.e)) -
            kd_.cwiseProduct(VectorN(jinv * (J * qd - t.xd_c)));
  if constexpr (N == 6) {
    tau = t.theta.cwiseMax(-context_.torque_limit).cwiseMin(context_.torque_limit);
  } else {
    const VectorN tau_task =
        J.transpose() * (jinv.transpose() * t.theta) +
        NullSpaceTorque<N>(J, jinv, C_q, G_q, qd, state.q, context_.q_initial, kp_, kd_);
    tau = tau_task.cwiseMax(-context_.torque_limit).cwiseMin(context_.torque_limit);
  }
}

}  // namespace mmbench
