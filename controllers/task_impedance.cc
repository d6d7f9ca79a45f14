#include "controllers/task_impedance.h"

#include <Eigen/Geometry>
#include <stdexcept>
#include <type_traits>

#include "controllers/task_inertia.h"

namespace mmbench {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return S;
}

std::array<ContinuousTf, 6> Tfs(const std::array<TransferFunctionConfig, 6>& config, double scale,
                                bool times_s) {
  std::array<ContinuousTf, 6> tfs;
  for (int i = 0; i < 6; ++i) {
    tfs[i] = FrequencyScaled({config[i].num, config[i].den}, scale);
    if (times_s) tfs[i] = TimesS(tfs[i]);
  }
  return tfs;
}

FilterBank6 Bank(const std::array<TransferFunctionConfig, 6>& config, double scale, bool times_s,
                 double period, Discretization method, const char* key) {
  try {
    return FilterBank6(Tfs(config, scale, times_s), period, method);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("task_control.") + key + ": " + e.what());
  }
}

}  // namespace

TaskImpedanceController::TaskImpedanceController(const TaskControlConfig& config,
                                                 TaskControllerVariant variant,
                                                 const JointPdConfig& null_space)
    : config_(config), variant_(variant), null_space_(null_space) {}

void TaskImpedanceController::Configure(const ControllerContext& context) {
  const int n = context.model->dof();
  CheckTaskArm(n, null_space_, n > 6, "the task-space controllers", "null-space");
  context_ = context;
  K_d_ = Eigen::Map<const Vector6>(config_.K_d.data());
  D_d_ = Eigen::Map<const Vector6>(config_.D_d.data());
  if (n > 6) {
    kp_null_ = Eigen::Map<const Eigen::VectorXd>(null_space_.kp.data(), n);
    kd_null_ = Eigen::Map<const Eigen::VectorXd>(null_space_.kd.data(), n);
  }
  const Discretization method = ParseDiscretization(config_.discretization);
  filter_velocity_ = config_.ude_filter_input == "velocity";
  if (variant_.ude) {
    const double scale = config_.G_f2_bandwidth_scale;
    s_gf2_ = Bank(config_.G_f2, scale, true, context.period, method, "G_f2");
    gf2_ = Bank(config_.G_f2, scale, false, context.period, method, "G_f2");
  }
  if (variant_.extended_ude) {
    const double scale = config_.G_f1_bandwidth_scale;
    s_gf1_ = Bank(config_.G_f1, scale, true, context.period, method, "G_f1");
    gf1_ = Bank(config_.G_f1, scale, false, context.period, method, "G_f1");
  }
  if (variant_.net_coupling) {
    reaction_ = std::make_unique<BaseReaction>(*context.model, context.X_BA);
    tau_c_.setZero(n);
    imu_ = config_.base_acceleration == "imu";
  }
  dynamics_.emplace(*context.model);
  terms_.Resize(n);
  coupling_.Resize(n);
  if (n == 6) {
    last_.emplace<TaskTermsOf<6>>();
  } else if (n == 7) {
    last_.emplace<TaskTermsOf<7>>();
  } else {
    TaskTermsOf<Eigen::Dynamic>& t = last_.emplace<TaskTermsOf<Eigen::Dynamic>>();
    t.J.setZero(6, n);
    t.J_dot.setZero(6, n);
  }
}

void TaskImpedanceController::Reset(const MeasuredState&) {
  for (FilterBank6* bank : {&s_gf2_, &gf2_, &s_gf1_, &gf1_}) bank->Reset();
  s_hat_.setZero();
  std::visit([](auto& t) { t = std::decay_t<decltype(t)>(); }, last_);
  if (auto* t = std::get_if<TaskTermsOf<Eigen::Dynamic>>(&last_)) {
    t->J.setZero(6, context_.model->dof());
    t->J_dot.setZero(6, context_.model->dof());
  }
}

const Vector6& TaskImpedanceController::coupling_estimate() const {
  return std::visit([](const auto& t) -> const Vector6& { return t.mu_c_hat; }, last_);
}

void TaskImpedanceController::Update(const MeasuredState& state, const TaskReference& ref,
                                     Eigen::VectorXd& tau) noexcept {
  std::visit([&](auto& t) { UpdateOf(state, ref, tau, t); }, last_);
}

template <int N>
void TaskImpedanceController::UpdateOf(const MeasuredState& state, const TaskReference& ref,
                                       Eigen::VectorXd& tau, TaskTermsOf<N>& t) noexcept {
  using VectorN = Eigen::Matrix<double, N, 1>;
  dynamics_->Compute(state.q, state.qd, terms_);
  const Eigen::Isometry3d X_IA = state.base.X_IB * context_.X_BA;
  const FixedNominalTerms<N> fixed(terms_, state.qd);
  const auto& [qd, G_q, M_q, C_q, J_A, J_A_dot] = fixed;

  // the controller's frame F: {I} with the coupling model, else the arm's mount {A}
  Eigen::Matrix3d R_FI, R_FT;
  Eigen::Vector3d p_FT;
  if (variant_.coupling_model) {
    ComputeCoupling(context_.X_BA, state.base, terms_, state.qd, coupling_);
    const Eigen::Matrix3d R_IA = X_IA.linear();
    const Matrix6 B = BlockRotation(R_IA);
    const Matrix6 B_dot = BlockRotation(Skew(state.base.V_IB.tail<3>()) * R_IA);
    t.J = coupling_.J_hat;  // diag(R_IA, R_IA) J_A, already formed by eq. (kine7)
    t.J_dot = B_dot * J_A + B * J_A_dot;
    R_FI.setIdentity();
    R_FT = coupling_.X_IT.linear();
    p_FT = coupling_.X_IT.translation();
    t.x_dot = coupling_.x_dot;
  } else {
    t.J = J_A;
    t.J_dot = J_A_dot;
    R_FI = X_IA.linear().transpose();
    R_FT = terms_.X_AT.linear();
    p_FT = terms_.X_AT.translation();
    t.x_dot = t.J * qd;
  }
  const Matrix6 B_FI = BlockRotation(R_FI);

  // nominal task-space model, eq. (dynamics2.5)
  const Eigen::Matrix<double, N, 6> jinv =
      TaskInverse<N>(t.J, M_q, config_.dls_threshold, config_.dls_damping);
  t.M0 = jinv.transpose() * M_q * jinv;
  t.C0 = jinv.transpose() * (C_q - M_q * jinv * t.J_dot) * jinv;
  t.G0 = jinv.transpose() * G_q;

  // the reference in F; in the moving mount {A}, its twist and acceleration relative to {A}
  // with the base's own acceleration (not measured) taken as zero
  Eigen::Vector3d p_d = ref.p;
  Vector6 xd_d = ref.V, xdd_d = ref.A;
  if (!variant_.coupling_model) {
    const RelativeReference relative = RelativeToMount(ref, state.base, X_IA);
    p_d = relative.p;
    xd_d = relative.V;
    xdd_d = relative.A;
  }
  p_d = R_FI * p_d;
  xd_d = B_FI * xd_d;
  xdd_d = B_FI * xdd_d;
  const Eigen::Matrix3d R_d = R_FI * ref.R;

  // pose and velocity errors; orientation: the rotation vector of R R_d^T
  t.e.template head<3>() = p_FT - p_d;
  const Eigen::AngleAxisd e_r(R_FT * R_d.transpose());
  t.e.template tail<3>() = e_r.angle() * e_r.axis();
  t.e_dot = t.x_dot - xd_d;

  // the environment's wrench on the tool, about the tool point, from the flange sensor: the
  // flange wrench on the tool plus the tool's weight, balanced by the contact
  t.f_e = EnvironmentWrench(state.F_S, R_FT, R_FI, context_.tool_mass, context_.p_TS);
  const Vector6 f_e_d = -(B_FI * ref.f);
  const Matrix6 K_f = B_FI * ref.K_f.asDiagonal() * B_FI.transpose();

  // impedance, feedforward, and the estimates
  t.u =
      t.M0 * xdd_d - (D_d_.cwiseProduct(t.e_dot) + K_d_.cwiseProduct(t.e) - K_f * (t.f_e - f_e_d));
  t.f_ff = t.C0 * xd_d + t.G0 - t.f_e;
  t.mu_c_hat.setZero();
  if (variant_.net_coupling) {
    // the model's net coupling at the base's twist and acceleration as G_f1 estimates them from
    // odometry; with the IMU, the yaw rate is the gyro's as it reads (band-limited by the IMU
    // already: G_f1 would lag it 45 degrees at 0.5 Hz), the yaw acceleration the gyro's through
    // s G_f1, and the linear acceleration the accelerometer's, a = R_IB f + g (the base taken
    // as level: a tilt's g sin(theta) reads as acceleration, docs/sensors.md)
    Vector6 V = state.base.V_IB;
    if (imu_) V(5) = state.imu_gyro.z();
    BaseMotion base;
    base.state.X_IB = state.base.X_IB;
    base.state.V_IB = gf1_.Step(V);
    base.A_IB = s_gf1_.Step(V);
    if (imu_) {
      base.state.V_IB(5) = V(5);
      base.A_IB.head<2>() = (state.base.X_IB.linear() * state.imu_accel).head<2>();
    }
    reaction_->Torque(state.q, state.qd, base, tau_c_);
    Vector6 v_b, v_b_dot;
    BaseShareOfToolTwist(coupling_, base, v_b, v_b_dot);
    t.mu_c_hat = t.M0 * v_b_dot + t.C0 * v_b - jinv.transpose() * VectorN(tau_c_);
    t.f_ff -= t.mu_c_hat;
  } else if (variant_.extended_ude) {
    const Vector6 v = t.x_dot - t.J * qd;  // eta_dot + d
    t.mu_c_hat = filter_velocity_
                     ? Vector6(config_.G_f1_factor * (t.M0 * s_gf1_.Step(v)) + t.C0 * gf1_.Step(v))
                     : Vector6(config_.G_f1_factor * s_gf1_.Step(t.M0 * v) + gf1_.Step(t.C0 * v));
    t.f_ff -= t.mu_c_hat;
  }
  t.s_hat = s_hat_;
  t.f = t.f_ff + t.u - t.s_hat;

  // joint torques within the limits, and the feedback force that was really applied
  if constexpr (N == 6) {
    tau = (t.J.transpose() * t.f).cwiseMax(-context_.torque_limit).cwiseMin(context_.torque_limit);
  } else {
    // the self-motion: a joint PD towards the start configuration in the task's null space
    const VectorN tau_task =
        t.J.transpose() * t.f + NullSpaceTorque<N>(t.J, jinv, C_q, G_q, qd, state.q,
                                                   context_.q_initial, kp_null_, kd_null_);
    tau = tau_task.cwiseMax(-context_.torque_limit).cwiseMin(context_.torque_limit);
  }
  t.f_fb = jinv.transpose() * tau - t.f_ff;
  if (variant_.ude) {
    s_hat_ =
        (filter_velocity_ ? Vector6(t.M0 * s_gf2_.Step(t.x_dot)) : s_gf2_.Step(t.M0 * t.x_dot)) -
        gf2_.Step(t.f_fb);
  }
}

}  // namespace mmbench
