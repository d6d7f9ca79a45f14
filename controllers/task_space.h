// The task-space pieces that every task controller forms the same way (docs/controllers.md): the
// reference as the moving mount {A} sees it, the environment's wrench on the tool from the flange
// sensor, and the damped inverses of the tool Jacobian. Real-time safe: no heap allocation.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "controllers/controller.h"
#include "controllers/joint_pd_params.h"
#include "controllers/task_inertia.h"

namespace mmbench {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

// Throws std::invalid_argument unless an arm of n joints suits `who`: 6 joints or more, and
// the joint PD gains `gains` sized n where it uses them (`needs_gains`; `use` says for what).
void CheckTaskArm(int n, const JointPdConfig& gains, bool needs_gains, const std::string& who,
                  const std::string& use);

// The nominal terms an update uses, as fixed-size copies for an arm of N joints: products of
// fixed-size matrices never touch the heap.
template <int N>
struct FixedNominalTerms {
  FixedNominalTerms(const NominalTerms& t, const Eigen::VectorXd& rates)
      : qd(rates), G_q(t.G), M_q(t.M), C_q(t.C), J(t.J), J_dot(t.Jdot) {}
  Eigen::Matrix<double, N, 1> qd, G_q;
  Eigen::Matrix<double, N, N> M_q, C_q;
  Eigen::Matrix<double, 6, N> J, J_dot;
};

// diag(R, R): turns both halves of a twist or a wrench.
Matrix6 BlockRotation(const Eigen::Matrix3d& R);

// The reference relative to the moving mount, in {I}'s axes: the position from the mount's
// origin, the twist and acceleration less the mount's (the base's own acceleration, not
// measured, taken as zero). Turned by R_AI it is the reference in {A}.
struct RelativeReference {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Vector6 V = Vector6::Zero(), A = Vector6::Zero();
};
RelativeReference RelativeToMount(const TaskReference& ref, const BaseState& base,
                                  const Eigen::Isometry3d& X_IA);

// The environment's wrench on the tool about the tool point, in F, from the flange sensor
// wrench F_S: the flange's wrench on the tool plus the tool's weight (mass `tool_mass` beyond
// the sensor, which sits at p_TS in the tool frame), balanced by the contact. R_FT: the tool's
// orientation in F; R_FI: {I} in F.
Vector6 EnvironmentWrench(const Vector6& F_S, const Eigen::Matrix3d& R_FT,
                          const Eigen::Matrix3d& R_FI, double tool_mass,
                          const Eigen::Vector3d& p_TS);

// The damped least-squares inverse of a square J: V diag(s/(s^2 + l^2)) U^T, l^2 = 0 while the
// smallest singular value is >= eps, (1 - (s_min/eps)^2) damping^2 below.
Matrix6 DampedInverse(const Matrix6& J, double eps, double damping);

// The dynamically consistent inverse J_bar = Mq^-1 J^T Lambda, Lambda = (J Mq^-1 J^T)^-1,
// damped as DampedInverse damps J (controllers/task_inertia.h).
template <int N>
Eigen::Matrix<double, N, 6> ConsistentInverse(const Eigen::Matrix<double, 6, N>& J,
                                              const Eigen::Matrix<double, N, N>& M_q, double eps,
                                              double damping) {
  const Eigen::Matrix<double, N, 6> M_inv_Jt = M_q.ldlt().solve(J.transpose());
  return M_inv_Jt * DampedTaskInertia<N>(J, M_inv_Jt, eps, damping);
}

// The tool Jacobian's inverse for an arm of N joints: the damped inverse for six, the
// dynamically consistent one for more.
template <int N>
Eigen::Matrix<double, N, 6> TaskInverse(const Eigen::Matrix<double, 6, N>& J,
                                        const Eigen::Matrix<double, N, N>& M_q, double eps,
                                        double damping) {
  if constexpr (N == 6) {
    return DampedInverse(J, eps, damping);
  } else {
    return ConsistentInverse<N>(J, M_q, eps, damping);
  }
}

// The self-motion torque of an arm of more than six joints: a joint PD towards q_0 with its
// Coriolis and gravity torques, projected into the task's null space by N^T = I - J^T J_bar^T,
// so that it exerts no wrench at the tool.
template <int N>
Eigen::Matrix<double, N, 1> NullSpaceTorque(const Eigen::Matrix<double, 6, N>& J,
                                            const Eigen::Matrix<double, N, 6>& jinv,
                                            const Eigen::Matrix<double, N, N>& C_q,
                                            const Eigen::Matrix<double, N, 1>& G_q,
                                            const Eigen::Matrix<double, N, 1>& qd,
                                            const Eigen::VectorXd& q, const Eigen::VectorXd& q_0,
                                            const Eigen::VectorXd& kp, const Eigen::VectorXd& kd) {
  using MatrixN = Eigen::Matrix<double, N, N>;
  using VectorN = Eigen::Matrix<double, N, 1>;
  const int n = static_cast<int>(qd.size());
  const MatrixN null = MatrixN::Identity(n, n) - J.transpose() * jinv.transpose();
  const VectorN tau_0 = C_q * qd + G_q + kp.cwiseProduct(q_0 - q) - kd.cwiseProduct(qd);
  return null * tau_0;
}

}  // namespace mmbench
