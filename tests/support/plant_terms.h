// Test support: the plant's arm terms from MuJoCo in the nominal model's frames, to compare
// against KDL: a random arm state, the arm block of mj_fullM, the tool Jacobian in {A}.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <algorithm>
#include <functional>
#include <random>
#include <string>

#include "controllers/controller.h"
#include "scene/scene.h"
#include "sim/episode.h"

namespace mmbench::testing {

// Puts a random arm state (q in +-3 rad, qd in +-2 rad/s) on a still base at a random pose
// into `d`, returns q and qd, and runs mj_forward.
void RandomArmState(const Scene& scene, mjData* d, std::mt19937_64& rng, Eigen::VectorXd& q,
                    Eigen::VectorXd& qd);

// The arm joints' block of MuJoCo's joint-space inertia (mj_fullM).
Eigen::MatrixXd ArmMassMatrix(const Scene& scene, const mjData* d);

// The Jacobian of the tool site, rows [v; w] in the mount frame {A}, from mj_jacSite.
Eigen::MatrixXd ToolJacobianInA(const Scene& scene, const mjData* d);

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// diag(R, R): a rotation of both halves of a twist or wrench.
Matrix6 BlockDiagonal(const Eigen::Matrix3d& R);

// The plant at one state of base (x, y, yaw in {I}) and arm, and their rates.
struct PlantState {
  Eigen::Vector3d base, base_rate;
  Vector6 q, qd;
};

// Puts `x` into `d` (reset first) and runs mj_forward.
void Put(const Scene& scene, const PlantState& x, mjData* d);

// What the encoders and an exact odometry measure of `x`, put into `d`; no wrench.
MeasuredState Measured(const Scene& scene, const PlantState& x, const mjData* d);

// The tool site's Jacobian, rows [v; w] in {I}, arm columns.
Matrix6 WorldJacobian(const Scene& scene, const mjData* d);

// The tool site's twist [v; w] in {I}.
Vector6 SiteTwist(const Scene& scene, const mjData* d);

// d/dt of f along the state's motion, by central differences of its positions.
Matrix6 Derivative(const Scene& scene, const PlantState& x,
                   const std::function<Matrix6(const mjData*)>& f);

// The arm rows of mj_rne with the arm at x.q moving at `qd_arm`, the base still: the Coriolis
// and gravity torques C(q, qd_arm) qd_arm + G(q).
Vector6 ArmBias(const Scene& scene, const PlantState& x, const Vector6& qd_arm);

// The rotation vector of R by the matrix logarithm (rotations below pi).
Eigen::Vector3d Log(const Eigen::Matrix3d& R);

// Expects |a - b| within `tol` of |b|, on every element's scale.
template <class A>
void ExpectClose(const A& actual, const A& expected, double tol, const std::string& what) {
  const double scale = std::max(expected.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((actual - expected).cwiseAbs().maxCoeff(), tol * scale) << what << "\nactual\n"
                                                                    << actual << "\nexpected\n"
                                                                    << expected;
}

}  // namespace mmbench::testing
