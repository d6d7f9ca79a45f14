// Inverse kinematics of an imported arm's nominal chain, for the task's layout and its rated
// limits: KDL's Levenberg-Marquardt position solver to a tool pose in the mount frame, and, for
// an arm of more than six joints, the configuration at that pose where the task-space
// controllers' null-space PD towards the start configuration is at rest.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "model/nominal_model.h"

namespace mmbench {

// The joint PD of the start configuration, scaled per joint as the import's gains are
// (robot_import/fitted_gains.h): each joint's effective mass 1 / (M^-1)_ii at `M`.
Eigen::VectorXd JointMasses(const Eigen::MatrixXd& M);

// How far the arm is from a singularity at a tool Jacobian `J` (6 x n; m/rad): the smallest of
// its smallest singular value and, over every pair of joints, |J_i -+ J_j| / sqrt(2), which
// falls to 0 where two joint axes line up (J (e_i -+ e_j) = 0). For six joints that is the
// smallest singular value (it is never more than |J v| for a unit v); for more, it also sees
// a redundant arm's aligned axes (a 7-joint arm's wrist at joint 6 = 0), where the 6 x n
// Jacobian keeps its rank and the self-motion turns into the two joints turning against each
// other.
double SingularityDistance(const Eigen::MatrixXd& J);

class PoseSolver {
 public:
  explicit PoseSolver(const NominalModel& model);

  // A configuration from `seed` at which the tool is at `X_AT`; into `position` and `angle` how
  // far off it is (m; rad). Its pose and Jacobian in X_AT() and J().
  Eigen::VectorXd Solve(const Eigen::VectorXd& seed, const Eigen::Isometry3d& X_AT,
                        double& position, double& angle);

  // For an arm of more than six joints, `q` (at `X_AT`) moved along the pose's self-motion to the
  // rest point of a joint PD of stiffness `kp` towards `q0`, projected on the task's null space:
  // there kp (q0 - q) lies in the range of J^T, so the nearest configuration to q0 at the pose
  // in the metric kp; the null-space PD of controllers/task_impedance.h holds the arm there
  // whichever inverse of J it projects with. Six joints or fewer, or `kp` not finite and
  // positive: `q` as it is.
  Eigen::VectorXd Balance(const Eigen::VectorXd& q0, const Eigen::VectorXd& kp,
                          const Eigen::Isometry3d& X_AT, Eigen::VectorXd q);

  // the tool's pose and its geometric Jacobian in {A} (rows v, w; reference point the tool) at q
  void At(const Eigen::VectorXd& q);
  const Eigen::Isometry3d& X_AT() const { return X_AT_; }
  const Eigen::Matrix<double, 6, Eigen::Dynamic>& J() const { return J_; }

  // the joint-space inertia at q (armature included)
  Eigen::MatrixXd Inertia(const Eigen::VectorXd& q);

 private:
  KDL::Chain chain_;  // the solvers refer to it
  KDL::ChainIkSolverPos_LMA ik_;
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainJntToJacSolver jacobian_;
  NominalDynamics dynamics_;
  NominalTerms terms_;
  Eigen::Isometry3d X_AT_ = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_;
};

}  // namespace mmbench
