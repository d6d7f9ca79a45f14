#include "controllers/task_impedance.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <stdexcept>
#include <type_traits>

#include "controllers/task_inertia.h"

namespace mmbench {
namespace {

constexpr double kGravity = 9.81;  // m/s^2, along -z of {I}

Matrix6 BlockRotation(const Eigen::Matrix3d& R) {
  Matrix6 B = Matrix6::Zero();
  B.topLeftCorner<3, 3>() = R;
  B.bottomRightCorner<3, 3>() = R;
  return B;
}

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

// J_bar = Mq^-1 J^T Lambda, Lambda = (J Mq^-1 J^T)^-1 damped as Invert() damps J
template <int N>
Eigen::Matrix<double, N, 6> ConsistentInverse(const Eigen::Matrix<double, 6, N>& J,
                                              const Eigen::Matrix<double, N, N>& M_q, double eps,
                                              double damping) {
  const Eigen::Matrix<double, N, 6> M_inv_Jt = M_q.ldlt().solve(J.transpose());
  return M_inv_Jt * DampedTaskInertia<N>(J, M_inv_Jt, eps, damping);
}

}  // namespace

TaskImpedanceController::TaskImpedanceController(const TaskControlConfig& config,
                                                 TaskControllerVariant variant,
                                                 const JointPdConfig& null_space)
    : config_(config), variant_(variant), null_space_(null_space) {}

void TaskImpedanceController::Configure(const ControllerContext& context) {
  const int n = context.model->dof();
  if (n < 6) {
    throw std::invalid_argument(
        "the task-space controllers need an arm of 6 or more joints, the model has " +
        std::to_string(n));
  }
  if (n > 6 && static_cast<int>(null_space_.kp.size()) != n) {
    throw std::invalid_argument("joint_pd: the null-space gains have " +
                                std::to_string(null_space_.kp.size()) +
                                " entries but the robot has " + std::to_string(n) + " joints");
  }
  context_ = context;
  K_d_ = Eigen::Map<const Vector6>(config_.K_d.data());
  D_d_ = Eigen::Map<const Vector6>(config_.D_d.data());
  if (n > 6) {
    kp_null_ = Eigen::Map<const Eigen::VectorXd>(null_space_.kp.data(), n);
    kd_null_ = Eigen::Map<const Eigen::VectorXd>(null_space_.kd.data(), n);
  }
  const Discretization method = ParseDiscretization(config_.discretization);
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

Matrix6 TaskImpedanceController::Invert(const Matrix6& J) const {
  const Eigen::JacobiSVD<Matrix6> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector6 sigma = svd.singularValues();
  const double eps = config_.dls_threshold;
  const double sigma_min = sigma(5);
  const double lambda2 = sigma_min >= eps ? 0.0
                                          : (1.0 - (sigma_min / eps) * (sigma_min / eps)) *
                                                config_.dls_damping * config_.dls_damping;
  const Vector6 inv = sigma.cwiseQuotient((sigma.cwiseAbs2().array() + lambda2).matrix());
  Matrix6 jinv;
  jinv.noalias() = svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();
  return jinv;
}

void TaskImpedanceController::Update(const MeasuredState& state, const TaskReference& ref,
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
void TaskImpedanceController::UpdateOf(const MeasuredState& state, const TaskReference& ref,
                                       Eigen::VectorXd& tau, TaskTermsOf<N>& t) noexcept {
  using MatrixN = Eigen::Matrix<double, N, N>;
  using VectorN = Eigen::Matrix<double, N, 1>;
  dynamics_->Compute(state.q, state.qd, terms_);
  const Eigen::Isometry3d X_IA = state.base.X_IB * context_.X_BA;
  // fixed-size copies: products of fixed-size matrices never touch the heap
  const VectorN qd = state.qd;
  const MatrixN M_q = terms_.M, C_q = terms_.C;
  const Eigen::Matrix<double, 6, N> J_A = terms_.J, J_A_dot = terms_.Jdot;
  const VectorN G_q = terms_.G;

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
  Eigen::Matrix<double, N, 6> jinv;
  if constexpr (N == 6) {
    jinv = Invert(t.J);
  } else {
    jinv = ConsistentInverse<N>(t.J, M_q, config_.dls_threshold, config_.dls_damping);
  }
  t.M0 = jinv.transpose() * M_q * jinv;
  t.C0 = jinv.transpose() * (C_q - M_q * jinv * t.J_dot) * jinv;
  t.G0 = jinv.transpose() * G_q;

  // the reference in F; in the moving mount {A}, its twist and acceleration relative to {A}
  // with the base's own acceleration (not measured) taken as zero
  Eigen::Vector3d p_d = ref.p;
  Vector6 xd_d = ref.V, xdd_d = ref.A;
  if (!variant_.coupling_model) {
    const Eigen::Vector3d w = state.base.V_IB.tail<3>();
    const Eigen::Vector3d rho = X_IA.translation() - state.base.X_IB.translation();
    const Eigen::Vector3d r = ref.p - X_IA.translation();  // the reference from the mount
    // the reference's velocity and acceleration less the mount's, in {I}
    const Eigen::Vector3d v_rel = ref.V.head<3>() - state.base.V_IB.head<3>() - w.cross(rho);
    const Eigen::Vector3d a_rel = ref.A.head<3>() - w.cross(w.cross(rho));
    p_d = r;
    xd_d.head<3>() = v_rel - w.cross(r);
    xd_d.tail<3>() = ref.V.tail<3>() - w;
    xdd_d.head<3>() = a_rel - 2.0 * w.cross(v_rel) + w.cross(w.cross(r));
    xdd_d.tail<3>() = ref.A.tail<3>() - w.cross(ref.V.tail<3>());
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
  const Eigen::Vector3d f_flange = R_FT * state.F_S.head<3>();
  const Eigen::Vector3d t_flange =
      R_FT * state.F_S.tail<3>() + (R_FT * context_.p_TS).cross(f_flange);
  const Eigen::Vector3d weight = context_.tool_mass * (R_FI * Eigen::Vector3d(0.0, 0.0, -kGravity));
  t.f_e.template head<3>() = -(f_flange + weight);
  t.f_e.template tail<3>() = -t_flange;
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
    t.mu_c_hat = config_.G_f1_factor * s_gf1_.Step(t.M0 * v) + gf1_.Step(t.C0 * v);
    t.f_ff -= t.mu_c_hat;
  }
  t.s_hat = s_hat_;
  t.f = t.f_ff + t.u - t.s_hat;

  // joint torques within the limits, and the feedback force that was really applied
  if constexpr (N == 6) {
    tau = (t.J.transpose() * t.f).cwiseMax(-context_.torque_limit).cwiseMin(context_.torque_limit);
  } else {
    // the self-motion: a joint PD towards the start configuration, its Coriolis and gravity
    // torques, projected into the null space of the task (J_bar^T of it is zero)
    const int n = static_cast<int>(qd.size());
    const MatrixN null = MatrixN::Identity(n, n) - t.J.transpose() * jinv.transpose();
    const VectorN tau_0 = C_q * qd + G_q + kp_null_.cwiseProduct(context_.q_initial - state.q) -
                          kd_null_.cwiseProduct(qd);
    const VectorN tau_task = t.J.transpose() * t.f + null * tau_0;
    tau = tau_task.cwiseMax(-context_.torque_limit).cwiseMin(context_.torque_limit);
  }
  t.f_fb = jinv.transpose() * tau - t.f_ff;
  if (variant_.ude) s_hat_ = s_gf2_.Step(t.M0 * t.x_dot) - gf2_.Step(t.f_fb);
}

}  // namespace mmbench
