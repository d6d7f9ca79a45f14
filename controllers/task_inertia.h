// The task-space mass of an arm, Lambda = (J Mq^-1 J^T)^-1 (Khatib 1987), damped near a
// singularity: the eigenvalues s^2 of J Mq^-1 J^T (the squared singular values of J Mq^-1/2)
// below eps^2 get l^2 = (1 - s_min^2 / eps^2) damping^2 added, as the damped least squares of
// the task-space controllers damp J (docs/controllers.md). Real-time safe for fixed sizes.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace mmbench {

// Lambda from J (6 x N) and M_inv_Jt = Mq^-1 J^T (N x 6).
template <int N>
Eigen::Matrix<double, 6, 6> DampedTaskInertia(const Eigen::Matrix<double, 6, N>& J,
                                              const Eigen::Matrix<double, N, 6>& M_inv_Jt,
                                              double eps, double damping) {
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  const Eigen::SelfAdjointEigenSolver<Matrix6> eigen(J * M_inv_Jt);
  const Eigen::Matrix<double, 6, 1> sigma2 = eigen.eigenvalues().cwiseMax(0.0);
  const double sigma_min2 = sigma2(0);
  const double lambda2 =
      sigma_min2 >= eps * eps ? 0.0 : (1.0 - sigma_min2 / (eps * eps)) * damping * damping;
  const Eigen::Matrix<double, 6, 1> inv = (sigma2.array() + lambda2).inverse().matrix();
  return eigen.eigenvectors() * inv.asDiagonal() * eigen.eigenvectors().transpose();
}

}  // namespace mmbench
