// Test support: the plant's arm terms from MuJoCo in the nominal model's frames, to compare
// against KDL: a random arm state, the arm block of mj_fullM, the tool Jacobian in {A}.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <random>

#include "scene/scene.h"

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

// The tool site's Jacobian, rows [v; w] in {I}, arm columns.
Matrix6 WorldJacobian(const Scene& scene, const mjData* d);

// The tool site's twist [v; w] in {I}.
Vector6 SiteTwist(const Scene& scene, const mjData* d);

}  // namespace mmbench::testing
