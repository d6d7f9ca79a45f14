// The controllers' nominal model of the arm: an Orocos KDL chain from the arm's mount {A} to the
// tool point {T}, with its joint-space dynamics and tool kinematics. It knows nothing of MuJoCo:
// the plant is simulated elsewhere, and the two agree only as far as their parameters do.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <memory>
#include <string>
#include <vector>

namespace KDL {
class ChainDynParam;
}  // namespace KDL

namespace mmbench {

class KdlAtPose;

// Parameters of the nominal model; the mismatch knobs default to the description as written.
struct NominalModelOptions {
  std::string root_link = "base_link";         // arm mount frame {A}
  std::string tip_link = "tool_center";        // controlled tool point {T}
  double mass_scale = 1.0;                     // multiplies every link's mass and inertia (-)
  double payload_mass = 0.0;                   // point mass added at the tool point (kg)
  std::vector<double> armature;                // rotor inertia per joint (kg m^2); empty: none
  Eigen::Vector3d gravity_A{0.0, 0.0, -9.81};  // gravity in {A} (m/s^2)
};

// Constant description: the chain with the options applied. Shared by every workspace.
class NominalModel {
 public:
  NominalModel(const KDL::Chain& chain, NominalModelOptions options);
  // Loads `path` (URDF) and extracts the chain between the options' root and tip links.
  static NominalModel FromUrdfFile(const std::string& path, NominalModelOptions options);

  int dof() const { return static_cast<int>(chain_.getNrOfJoints()); }
  const KDL::Chain& chain() const { return chain_; }
  const NominalModelOptions& options() const { return options_; }

 private:
  KDL::Chain chain_;
  NominalModelOptions options_;
};

// Every nominal term at one state (q, qd), in {A}, at the tool point.
struct NominalTerms {
  Eigen::MatrixXd M;       // joint-space inertia, armature included (n x n)
  Eigen::MatrixXd C;       // Coriolis matrix (Christoffel form): C(q, qd) qd = Coriolis torques
  Eigen::VectorXd G;       // gravity torques (n)
  Eigen::MatrixXd J;       // geometric Jacobian of {T}: rows [v_AT; w_AT] in {A} (6 x n)
  Eigen::MatrixXd Jdot;    // its time derivative along qd (6 x n)
  Eigen::Isometry3d X_AT;  // tool pose in {A}

  void Resize(int n);
};

// Per-worker evaluator: KDL's solvers keep scratch buffers and its joints cache their last pose
// (mutable members), so each thread owns one, with its own copy of the chain.
class NominalDynamics {
 public:
  explicit NominalDynamics(const NominalModel& model);
  ~NominalDynamics();
  NominalDynamics(const NominalDynamics&) = delete;
  NominalDynamics& operator=(const NominalDynamics&) = delete;

  // Fills `out` (sized by Resize) at (q, qd). Real-time safe: no heap allocation.
  void Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, NominalTerms& out);
  // Only the gravity torques at q into `G` (sized n), for controllers that need no more.
  void ComputeGravity(const Eigen::VectorXd& q, Eigen::VectorXd& G);

  const NominalModel& model() const { return model_; }

 private:
  const NominalModel& model_;
  KDL::Chain chain_;                         // this evaluator's copy: the solvers below refer to it
  std::unique_ptr<KDL::ChainDynParam> dyn_;  // the inertia matrix
  std::unique_ptr<KdlAtPose> at_pose_;       // every other term
  struct Scratch;
  std::unique_ptr<Scratch> s_;
};

}  // namespace mmbench
