#include "controllers/task_space.h"

#include <Eigen/SVD>
#include <stdexcept>

namespace mmbench {
namespace {

constexpr double kGravity = 9.81;  // m/s^2, along -z of {I}

}  // namespace

void CheckTaskArm(int n, const JointPdConfig& gains, bool needs_gains, const std::string& who,
                  const std::string& use) {
  if (n < 6) {
    throw std::invalid_argument(who + " need an arm of 6 or more joints, the model has " +
                                std::to_string(n));
  }
  if (needs_gains && static_cast<int>(gains.kp.size()) != n) {
    throw std::invalid_argument("joint_pd: the " + use + " gains have " +
                                std::to_string(gains.kp.size()) + " entries but the robot has " +
                                std::to_string(n) + " joints");
  }
}

Matrix6 BlockRotation(const Eigen::Matrix3d& R) {
  Matrix6 B = Matrix6::Zero();
  B.topLeftCorner<3, 3>() = R;
  B.bottomRightCorner<3, 3>() = R;
  return B;
}

RelativeReference RelativeToMount(const TaskReference& ref, const BaseState& base,
                                  const Eigen::Isometry3d& X_IA) {
  const Eigen::Vector3d w = base.V_IB.tail<3>();
  const Eigen::Vector3d rho = X_IA.translation() - base.X_IB.translation();
  const Eigen::Vector3d r = ref.p - X_IA.translation();  // the reference from the mount
  // the reference's velocity and acceleration less the mount's, in {I}
  const Eigen::Vector3d v_rel = ref.V.head<3>() - base.V_IB.head<3>() - w.cross(rho);
  const Eigen::Vector3d a_rel = ref.A.head<3>() - w.cross(w.cross(rho));
  RelativeReference out;
  out.p = r;
  out.V.head<3>() = v_rel - w.cross(r);
  out.V.tail<3>() = ref.V.tail<3>() - w;
  out.A.head<3>() = a_rel - 2.0 * w.cross(v_rel) + w.cross(w.cross(r));
  out.A.tail<3>() = ref.A.tail<3>() - w.cross(ref.V.tail<3>());
  return out;
}

Vector6 EnvironmentWrench(const Vector6& F_S, const Eigen::Matrix3d& R_FT,
                          const Eigen::Matrix3d& R_FI, double tool_mass,
                          const Eigen::Vector3d& p_TS) {
  const Eigen::Vector3d f_flange = R_FT * F_S.head<3>();
  const Eigen::Vector3d t_flange = R_FT * F_S.tail<3>() + (R_FT * p_TS).cross(f_flange);
  const Eigen::Vector3d weight = tool_mass * (R_FI * Eigen::Vector3d(0.0, 0.0, -kGravity));
  Vector6 f_e;
  f_e.head<3>() = -(f_flange + weight);
  f_e.tail<3>() = -t_flange;
  return f_e;
}

Matrix6 DampedInverse(const Matrix6& J, double eps, double damping) {
  const Eigen::JacobiSVD<Matrix6> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector6 sigma = svd.singularValues();
  const double sigma_min = sigma(5);
  const double lambda2 =
      sigma_min >= eps ? 0.0 : (1.0 - (sigma_min / eps) * (sigma_min / eps)) * damping * damping;
  const Vector6 inv = sigma.cwiseQuotient((sigma.cwiseAbs2().array() + lambda2).matrix());
  Matrix6 jinv;
  jinv.noalias() = svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();
  return jinv;
}

}  // namespace mmbench
