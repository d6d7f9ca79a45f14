// Where an imported arm does the task of the paper's scenarios: its start configuration solved
// by inverse kinematics (KDL's Levenberg-Marquardt solver on the nominal chain) so that the tool
// starts at the UR5e scenario's pose in the world, and the wiping path checked within reach and
// within the joint limits; where it is not, the task (start pose and wall) moved towards the arm
// in steps, and an arm that reaches it nowhere refused (docs/robot_import.md#the-task).
#pragma once

#include <string>
#include <vector>

#include "robot_import/urdf_tree.h"
#include "scenario/scenario.h"

namespace mmbench {

// A layout keeps the arm's links this far from the wall along its path where it can (m); their
// clearance is measured up to kClearanceHorizon.
inline constexpr double kLayoutClearance = 0.02, kClearanceHorizon = 0.2;

struct TaskLayout {
  std::vector<double> initial_q;  // the start configuration (rad; m)
  double face_y = 0.0;            // the wall's face (m, world y)
  double shift = 0.0;             // how far the task moved towards the arm from the UR5e's (m)
  double min_singular = 0.0;      // the smallest singular value of the tool's Jacobian on the
                                  // path (m/rad): how far the arm keeps from a singularity
  double clearance = 0.0;         // the links' nearest approach to the wall on the path (m; at
                                  // most kClearanceHorizon: farther is not measured)
  int path_points = 0;            // the poses checked
};

// Lays out the task of `task_scenario` (a UR5e scenario: its start configuration places the
// tool, its wall, timeline and base motion give the path) for the arm of `arm`, imported as
// `mine` (its scene, nominal model and torque limits; initial_q any). Throws InputError naming
// the URDF when no layout reaches the whole path.
TaskLayout PlaceTask(const ArmTree& arm, const Scenario& task_scenario, Scenario mine);

}  // namespace mmbench
