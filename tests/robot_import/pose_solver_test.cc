// The import's inverse kinematics (robot_import/pose_solver.h): the rest point of a redundant
// arm's null-space PD checked by a second formulation (the self-motion found from the solver's
// forward kinematics alone, by finite differences), and the distance from a singularity against
// a Jacobian with two joint axes in line.
#include "robot_import/pose_solver.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <filesystem>
#include <limits>

#include "robot_import/test_robot.h"
#include "support/cli.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;

// the tool's pose as a 6-vector (position, rotation vector from X_ref), for finite differences
Eigen::Matrix<double, 6, 1> Offset(const Eigen::Isometry3d& X, const Eigen::Isometry3d& X_ref) {
  Eigen::Matrix<double, 6, 1> d;
  d.head<3>() = X.translation() - X_ref.translation();
  const Eigen::AngleAxisd turn(X.linear() * X_ref.linear().transpose());
  d.tail<3>() = turn.angle() * turn.axis();
  return d;
}

TEST(PoseSolverTest, ASevenJointArmRestsWhereNoSelfMotionBringsItNearerItsStart) {
  const testing::TempDir dir("pose_solver");
  const fs::path urdf = testing::WriteTestRobot(dir.path(), testing::SevenJointArmUrdf());
  NominalModelOptions options;
  options.tip_link = "tool0";
  const NominalModel model = NominalModel::FromUrdfFile(urdf.string(), options);
  PoseSolver solver(model);
  Eigen::VectorXd q0(7);
  q0 << 0.1, -0.4, 0.2, -2.0, 0.3, 1.8, 0.5;
  const Eigen::VectorXd kp = JointMasses(solver.Inertia(q0));
  // a pose 8 cm and 0.2 rad away from the start's
  solver.At(q0);
  Eigen::Isometry3d goal = solver.X_AT();
  goal.translation() += Eigen::Vector3d(0.05, -0.04, 0.05);
  goal.rotate(Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 1, 0).normalized()));
  double position = 0.0, angle = 0.0;
  const Eigen::VectorXd reached = solver.Solve(q0, goal, position, angle);
  ASSERT_LT(position, 1e-9);
  const Eigen::VectorXd q = solver.Balance(q0, kp, goal, reached);
  solver.At(q);
  EXPECT_LT(Offset(solver.X_AT(), goal).norm(), 1e-8);

  // the self-motion at q: the null vector of the pose's finite-difference Jacobian
  Eigen::Matrix<double, 6, 7> J;
  const double h = 1e-6;
  for (int j = 0; j < 7; ++j) {
    Eigen::VectorXd plus = q, minus = q;
    plus(j) += h, minus(j) -= h;
    solver.At(plus);
    const Eigen::Isometry3d X_plus = solver.X_AT();
    solver.At(minus);
    J.col(j) = Offset(X_plus, solver.X_AT()) / (2 * h);
  }
  const Eigen::VectorXd n = Eigen::JacobiSVD<Eigen::MatrixXd>(J, Eigen::ComputeFullV).matrixV().col(6);
  const Eigen::VectorXd force = kp.asDiagonal() * (q0 - q);  // the PD's torque at rest
  ASSERT_GT(force.norm(), 1e-2);  // q0 is not at the pose: the test has something to find
  EXPECT_LT(std::abs(n.dot(force)), 1e-5 * force.norm());
  const auto distance = [&](const Eigen::VectorXd& x) { return (q0 - x).dot(kp.asDiagonal() * (q0 - x)); };
  // along the self-motion either way (back on the pose), the arm only gets farther from q0
  for (double step : {-0.05, -0.01, 0.01, 0.05}) {
    const Eigen::VectorXd moved = solver.Solve(q + step * n, goal, position, angle);
    ASSERT_LT(position, 1e-8);
    EXPECT_GT(distance(moved), distance(q)) << step;
  }
  // a six-joint arm has no self-motion: its configuration as solved
  const Eigen::VectorXd six = Eigen::VectorXd::Constant(6, 0.3);
  EXPECT_EQ(solver.Balance(six, Eigen::VectorXd::Ones(6), goal, six), six);
  // a stiffness from a singular inertia (inf, NaN, 0) balances nothing: the configuration as
  // solved, never a NaN
  for (double bad : {std::numeric_limits<double>::infinity(), std::nan(""), 0.0}) {
    Eigen::VectorXd broken = kp;
    broken(6) = bad;
    EXPECT_EQ(solver.Balance(q0, broken, goal, reached), reached) << bad;
  }
}

TEST(PoseSolverTest, TheDistanceFromASingularitySeesTwoJointAxesInLine) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Identity(6, 6);
  J(0, 1) = 0.3;
  EXPECT_NEAR(SingularityDistance(J),
              Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().minCoeff(), 1e-12);
  // a seventh column along the first, nearly: the 6 x 7 Jacobian keeps its rank
  Eigen::MatrixXd seven(6, 7);
  seven << J, J.col(0) + 1e-3 * Eigen::VectorXd::Unit(6, 5);
  EXPECT_GT(Eigen::JacobiSVD<Eigen::MatrixXd>(seven).singularValues().minCoeff(), 0.1);
  EXPECT_NEAR(SingularityDistance(seven), 1e-3 / std::sqrt(2.0), 1e-12);
  seven.col(6) = -seven.col(6);  // the axis reversed: in line all the same
  EXPECT_NEAR(SingularityDistance(seven), 1e-3 / std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace mmbench
