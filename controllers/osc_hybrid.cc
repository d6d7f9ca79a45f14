#include "controllers/osc_hybrid.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "controllers/task_inertia.h"

namespace mmbench {
namespace {

constexpr double kGravity = 9.81;  // m/s^2, along -z of {I}

}  // namespace

OscHybridController::OscHybridController(const OscHybridConfig& config) : config_(config) {}

void OscHybridController::Configure(const ControllerContext& context) {
  const int n = context.model->dof();
  if (n < 6) {
    throw std::invalid_argument("osc_hybrid needs an arm of 6 or more joints, the model has " +
                                std::to_string(n));
  }
  context_ = context;
  K_ = Eigen::Map<const Vector6>(config_.motion_stiffness_task.data());
  D_ = 2.0 * K_.cwiseSqrt().cwiseProduct(
                 Eigen::Map<const Vector6>(config_.motion_damping_ratio_task.data()));
  dynamics_.emplace(*context.model);
  terms_.Resize(n);
  coupling_.Resize(n);
  if (n == 6) {
    last_.emplace<OscTermsOf<6>>();
  } else if (n == 7) {
    last_.emplace<OscTermsOf<7>>();
  } else {
    last_.emplace<OscTermsOf<Eigen::Dynamic>>();
  }
  Reset(MeasuredState());
}

void OscHybridController::Reset(const MeasuredState&) {
  integral_.setZero();
  std::visit([](auto& t) { t = std::decay_t<decltype(t)>(); }, last_);
  if (auto* t = std::get_if<OscTermsOf<Eigen::Dynamic>>(&last_)) {
    const int n = context_.model->dof();
    t->J.setZero(6, n);
    t->J_dot.setZero(6, n);
    t->tau_null.setZero(n);
  }
}

void OscHybridController::Update(const MeasuredState& state, const TaskReference& ref,
                                 Eigen::VectorXd& tau) noexcept {
  switch (last_.index()) {
    case 0:
      return UpdateOf(state, ref, tau, std::get<0>(last_));
    case 1:
      return UpdateOf(state, ref, tau, std::get<1>(last_));
    default:
      return UpdateOf(state, ref, tau, std::get<2>(last_));
  }
}

template <int N>
void OscHybridController::UpdateOf(const MeasuredState& state, const TaskReference& ref,
                                   Eigen::VectorXd& tau, OscTermsOf<N>& t) noexcept {
  using MatrixN = Eigen::Matrix<double, N, N>;
  using VectorN = Eigen::Matrix<double, N, 1>;
  dynamics_->Compute(state.q, state.qd, terms_);
  ComputeCoupling(context_.X_BA, state.base, terms_, state.qd, coupling_);
  // fixed-size copies: products of fixed-size matrices never touch the heap
  const VectorN qd = state.qd;
  const MatrixN M_q = terms_.M, C_q = terms_.C;
  const Eigen::Matrix<double, 6, N> J_A_dot = terms_.Jdot;
  const VectorN G_q = terms_.G;
  const VectorN bias = C_q * qd + G_q;

  // the Jacobian in {I}, J = diag(R_IA, R_IA) J_A, and its derivative as the base turns
  const Eigen::Matrix3d R_IA = (state.base.X_IB * context_.X_BA).linear();
  const Eigen::Vector3d w = state.base.V_IB.tail<3>();
  Eigen::Matrix3d W;
  W << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  t.J = coupling_.J_hat;
  t.J_dot.template topRows<3>() =
      W * t.J.template topRows<3>() + R_IA * J_A_dot.template topRows<3>();
  t.J_dot.template bottomRows<3>() =
      W * t.J.template bottomRows<3>() + R_IA * J_A_dot.template bottomRows<3>();
  t.x_dot = coupling_.x_dot;

  // task-space mass Lambda = (J Mq^-1 J^T)^-1, its eigenvalues damped near a singularity
  const Eigen::Matrix<double, N, 6> M_inv_Jt = M_q.ldlt().solve(t.J.transpose());
  t.Lambda = DampedTaskInertia<N>(t.J, M_inv_Jt, config_.dls_threshold, config_.dls_damping);

  // pose and twist errors in {I}; orientation: the rotation vector of R R_d^T
  const Eigen::Isometry3d& X_IT = coupling_.X_IT;
  t.e.template head<3>() = X_IT.translation() - ref.p;
  const Eigen::AngleAxisd e_r(X_IT.linear() * ref.R.transpose());
  t.e.template tail<3>() = e_r.angle() * e_r.axis();
  t.e_dot = t.x_dot - ref.V;

  // the tool's wrench on the environment about the tool point, from the flange sensor: minus
  // the environment's, which balances the flange's wrench on the tool and the tool's weight
  const Eigen::Matrix3d& R_IT = X_IT.linear();
  const Eigen::Vector3d f_flange = R_IT * state.F_S.head<3>();
  const Eigen::Vector3d weight = context_.tool_mass * Eigen::Vector3d(0.0, 0.0, -kGravity);
  t.f_c.template head<3>() = f_flange + weight;
  t.f_c.template tail<3>() = R_IT * state.F_S.tail<3>() + (R_IT * context_.p_TS).cross(f_flange);

  // the selection: the reference's force-gain axes are force-controlled, the others free
  for (int i = 0; i < 6; ++i) t.force_axes(i) = ref.K_f(i) != 0.0 ? 1.0 : 0.0;
  const Vector6 motion_axes = Vector6::Ones() - t.force_axes;

  // force control with a bounded integral, which restarts whenever an axis leaves force control
  t.e_f = t.force_axes.cwiseProduct(ref.f - t.f_c);
  const double limit = config_.contact_integral_limit;
  integral_ = (integral_ + config_.contact_wrench_integral_task * context_.period * t.e_f)
                  .cwiseProduct(t.force_axes)
                  .cwiseMax(-limit)
                  .cwiseMin(limit);
  t.f_integral = integral_;
  t.f_force = t.force_axes.cwiseProduct(ref.f + config_.contact_wrench_stiffness_task * t.e_f) +
              t.f_integral;

  // the decoupled unit-mass command: PD on the free axes, damping on the force axes
  t.a = motion_axes.cwiseProduct(ref.A - K_.cwiseProduct(t.e) - D_.cwiseProduct(t.e_dot)) -
        config_.contact_damping_task * t.force_axes.cwiseProduct(t.x_dot);
  t.f_motion = t.Lambda * (t.a - t.J_dot * qd);
  t.F = t.f_motion + t.f_force;

  // joint torques: the task's, the nominal Coriolis and gravity torques, and on a redundant arm
  // the posture control projected into the null space of the task (J_bar^T of it is zero)
  VectorN tau_task = t.J.transpose() * t.F + bias;
  if constexpr (N != 6) {
    const int n = static_cast<int>(qd.size());
    const Eigen::Matrix<double, 6, N> J_bar_t = t.Lambda * M_inv_Jt.transpose();
    const MatrixN null = MatrixN::Identity(n, n) - t.J.transpose() * J_bar_t;
    const double K_n = config_.nullspace_stiffness;
    const double D_n = 2.0 * std::sqrt(K_n) * config_.nullspace_damping_ratio;
    const VectorN q_err = context_.q_initial - state.q;
    t.tau_null = null * (M_q * (K_n * q_err - D_n * qd));
    tau_task += t.tau_null;
  }
  tau = tau_task.cwiseMax(-context_.torque_limit).cwiseMin(context_.torque_limit);
}

}  // namespace mmbench
