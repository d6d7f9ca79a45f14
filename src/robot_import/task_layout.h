// Where an imported arm does the task of the paper's scenarios: its start configuration solved
// by inverse kinematics (KDL's Levenberg-Marquardt solver on the nominal chain) so that the tool
// starts at the UR5e scenario's pose in the world, and the wiping path checked within reach and
// within the joint limits at a few poses, the best starts then along the whole reference
// (robot_import/reference_path.h) for the links' clearance and the distance from a singularity;
// where it is not, the task (start pose and wall) moved towards the arm in steps; where it
// reaches it nowhere, what got farthest, for the mount search (robot_import/mount_search.h) and
// the refusal (docs/robot_import.md#the-task).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "robot_import/urdf_tree.h"
#include "scenario/scenario.h"

namespace mmbench {

// A layout keeps the arm's links this far from the wall along its path where it can (m); their
// clearance is measured up to kClearanceHorizon.
inline constexpr double kLayoutClearance = 0.02, kClearanceHorizon = 0.2;
// Along the reference, the links' clearance is also measured with the base farther each way
// along y by this many RMS of the random changes' excursion (sim/base_command.h), which a 65 s
// run reaches about once.
inline constexpr double kExcursionSigmas = 3.0;

struct TaskLayout {
  std::vector<double> initial_q;  // the start configuration (rad; m)
  double face_y = 0.0;            // the wall's face (m, world y)
  double shift = 0.0;             // how far the task moved towards the arm from the UR5e's (m)
  double min_singular = 0.0;      // how far the arm keeps from a singularity on the path (m/rad;
                                  // robot_import/pose_solver.h: SingularityDistance)
  double clearance = 0.0;         // the links' nearest approach to the wall on the path (m; at
                                  // most kClearanceHorizon: farther is not measured)
  int path_points = 0;            // the poses checked
};

// Whether layout `a` is better than `b`: clear of the wall by kLayoutClearance where the other is
// not; both clear, farther from a singularity (the larger min_singular); neither, farther from
// the wall (the larger clearance).
bool BetterLayout(const TaskLayout& a, const TaskLayout& b);

// What a layout that found no whole path got farthest with, for the refusal.
struct LayoutFailure {
  int reached = 0;         // the poses its best start configuration reached (the start first)
  double shift = 0.0;      // the task's shift then (m)
  std::string best;        // "the best start configuration reaches N of the 10 wiping poses; ..."
  std::string from_start;  // what the unshifted task reached: "it reaches N of the 10 ..."
};

// Lays out the task of `task_scenario` (a UR5e scenario: its start configuration places the
// tool, its wall, timeline and base motion give the path) for the arm of `arm`, imported as
// `mine` (its scene, nominal model and torque limits; initial_q any). Without a layout that
// reaches the whole path, returns none and fills `failure`.
std::optional<TaskLayout> PlaceTask(const ArmTree& arm, const Scenario& task_scenario,
                                    Scenario mine, LayoutFailure& failure);

// The refusal of an arm that reaches the task nowhere: the UR5e scenarios' layout, what the arm
// reached from its start (`from_start`), the task's shifts and `searched` (", nor ..." or ""),
// and the best found (`best`, at `best_at`: "at the mount ... " or "").
std::string LayoutRefusal(const Scenario& task_scenario, const std::string& from_start,
                          const std::string& searched, const LayoutFailure& best,
                          const std::string& best_at);

}  // namespace mmbench
