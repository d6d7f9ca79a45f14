#include "robot_import/pose_solver.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "model/kdl_eigen.h"

namespace mmbench {
namespace {

// the balance's iterations end when a step moves the arm less than this (rad) or after so many;
// a step moves no joint farther than kMaxBalanceStep (rad)
constexpr double kBalanceTolerance = 1e-9, kMaxBalanceStep = 0.1;
constexpr int kBalanceIterations = 100;

}  // namespace

Eigen::VectorXd JointMasses(const Eigen::MatrixXd& M) {
  return M.inverse().diagonal().cwiseInverse();
}

double SingularityDistance(const Eigen::MatrixXd& J) {
  double d = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().minCoeff();
  for (int i = 0; i < J.cols(); ++i) {
    for (int j = i + 1; j < J.cols(); ++j) {
      d = std::min(d, std::min((J.col(i) - J.col(j)).norm(), (J.col(i) + J.col(j)).norm()) /
                          std::sqrt(2.0));
    }
  }
  return d;
}

PoseSolver::PoseSolver(const NominalModel& model)
    : chain_(model.chain()),
      ik_(chain_, Eigen::Matrix<double, 6, 1>::Ones(), 1e-12, 1000),
      fk_(chain_),
      jacobian_(chain_),
      dynamics_(model),
      J_(6, model.dof()) {
  terms_.Resize(model.dof());
}

Eigen::VectorXd PoseSolver::Solve(const Eigen::VectorXd& seed, const Eigen::Isometry3d& X_AT,
                                  double& position, double& angle) {
  KDL::JntArray in(seed.size()), out(seed.size());
  in.data = seed;
  ik_.CartToJnt(in, ToKdl(X_AT), out);
  position = angle = std::numeric_limits<double>::infinity();
  if (!out.data.allFinite()) return out.data;
  At(out.data);
  position = (X_AT_.translation() - X_AT.translation()).norm();
  angle = Eigen::AngleAxisd(X_AT_.linear() * X_AT.linear().transpose()).angle();
  return out.data;
}

Eigen::VectorXd PoseSolver::Balance(const Eigen::VectorXd& q0, const Eigen::VectorXd& kp,
                                    const Eigen::Isometry3d& X_AT, Eigen::VectorXd q) {
  // six joints or fewer: no self-motion; a stiffness not finite and positive (a singular
  // inertia, say an arm's massless wrist without armature): no metric to balance in
  if (q.size() <= 6 || !kp.allFinite() || (kp.array() <= 0.0).any()) return q;
  const Eigen::VectorXd kp_inv = kp.cwiseInverse();
  // Gauss-Newton steps of the constrained problem: the step of least kp-norm from q0 - q that
  // makes the pose's error zero to first order, q0 - q + kp^-1 J^T (J kp^-1 J^T)^-1 (dx - J e)
  for (int k = 0; k < kBalanceIterations; ++k) {
    At(q);
    Eigen::Matrix<double, 6, 1> dx;
    dx.head<3>() = X_AT.translation() - X_AT_.translation();
    const Eigen::AngleAxisd turn(X_AT.linear() * X_AT_.linear().transpose());
    dx.tail<3>() = turn.angle() * turn.axis();
    const Eigen::VectorXd e = q0 - q;
    const Eigen::MatrixXd JW = J_ * kp_inv.asDiagonal();
    Eigen::VectorXd step =
        e + kp_inv.asDiagonal() *
                (J_.transpose() * (JW * J_.transpose()).ldlt().solve(dx - J_ * e));
    if (!step.allFinite()) break;
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > kMaxBalanceStep) step *= kMaxBalanceStep / largest;
    q += step;
    if (step.norm() < kBalanceTolerance) break;
  }
  double position = 0.0, angle = 0.0;
  return Solve(q, X_AT, position, angle);  // onto the pose to the solver's precision
}

void PoseSolver::At(const Eigen::VectorXd& q) {
  KDL::JntArray joints(q.size());
  joints.data = q;
  KDL::Frame frame;
  fk_.JntToCart(joints, frame);
  X_AT_ = ToEigen(frame);
  KDL::Jacobian jacobian(q.size());
  jacobian_.JntToJac(joints, jacobian);
  J_ = jacobian.data;
}

Eigen::MatrixXd PoseSolver::Inertia(const Eigen::VectorXd& q) {
  dynamics_.Compute(q, Eigen::VectorXd::Zero(q.size()), terms_);
  return terms_.M;
}

}  // namespace mmbench
