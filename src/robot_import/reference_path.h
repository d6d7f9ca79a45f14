// The wiping task's reference along its whole timeline as an imported arm follows it: the tool's
// reference (sim/task_reference.h) relative to the mount as the base's commanded path carries it
// (random changes left out), solved by nominal inverse kinematics from the start configuration,
// each sample from the one before, a redundant arm where its null-space PD holds it
// (robot_import/pose_solver.h). For the layout's choice of a start (robot_import/task_layout.h)
// and the check of the rated limits (robot_import/task_limits.h).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "model/nominal_model.h"
#include "scenario/scenario.h"
#include "scene/scene.h"

namespace mmbench {

// The pose the tool of `scene` takes at configuration `q` (the base at its start), in {I}, with
// the base's (MuJoCo's forward kinematics).
struct Placed {
  Eigen::Isometry3d X_IT, X_IB;
};
Placed Place(const Scene& scene, const std::vector<double>& q);

struct ReferencePath {
  double period = 0.0;                   // s between samples, the first at t = 0
  std::vector<Eigen::VectorXd> q;        // the configuration at each sample (rad; m)
  std::vector<Eigen::Vector3d> base;     // the base's planar displacement from its start then
                                         // (x, y in m, yaw in rad)
  std::vector<Eigen::Vector3d> force_A;  // the desired contact force then, in the mount frame (N)
  std::vector<Eigen::Isometry3d> X_AT;   // the tool's reference then, in the mount frame
  double left_reach_at = -1.0;  // when the reference left the arm's reach (s; the samples end
                                // there), -1 for never
};

// The path of `s`'s reference from its initial_q against its wall, on `scene` (the arm of `s`,
// any start) and `model` (its nominal model), sampled every `period` over s.duration.
ReferencePath SolveReferencePath(const Scenario& s, const Scene& scene, const NominalModel& model,
                                 double period);

}  // namespace mmbench
