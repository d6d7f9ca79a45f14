// mmbench import-urdf: a ROS-style URDF (meshes in any format assimp reads) turned into what
// mmbench runs: DIR/scene.xml (mmbench's world with this arm), DIR/meshes/ (binary STL),
// DIR/robot.urdf (the controllers' nominal model) and, for an arm of six or more joints,
// DIR/scenario.yaml (the paper's high-dynamic wiping task on it) and DIR/hold.yaml.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/data_dir.h"
#include "robot_import/fitted_gains.h"
#include "robot_import/mesh_convert.h"
#include "robot_import/mount_search.h"
#include "robot_import/task_layout.h"
#include "robot_import/task_limits.h"

namespace mmbench {

// The rotor inertia the import adds to every moving joint of the plant (and of the scenario's
// nominal model) unless --armature says otherwise: MuJoCo Menagerie's for the UR5e, which
// models/scene.xml gives it. A URDF carries none, and on an arm's bare rigid bodies the task-space
// controllers at 125 Hz can shake a light wrist apart (docs/robot_import.md).
inline constexpr double kDefaultArmature = 0.1;
struct ImportOptions {
  std::string urdf;
  std::string out;
  bool force = false;     // --force: replace an existing output of mmbench
  std::string tool_link;  // "": the child link of the last moving joint
  PackagePaths packages;
  std::optional<std::array<double, 3>> base_mount;  // in the base frame; default: the world's
  std::vector<double> initial_q;                    // the scenario's; empty: zeros
  double armature = kDefaultArmature;               // on every moving joint (kg m^2; kg)
  double simplify_visuals = 1.0;  // the fraction of their triangles the visual meshes keep
  std::string world = DataDir() + "/models/scene.xml";
  // the task of the wiping scenario, laid out for the arm (robot_import/task_layout.h); "":
  // no scenarios written (the scene, meshes and nominal model only)
  std::string task = DataDir() + "/scenarios/paper/high_dynamic.yaml";
};

struct ImportSummary {
  std::string robot;  // the URDF's robot name
  int moving_joints = 0;
  int mesh_files = 0;        // STL files written
  bool scenario = false;     // whether DIR/scenario.yaml and hold.yaml were written (6+ joints)
  TaskLayout layout;         // the wiping task's start and wall (when written)
  Mount mount{};             // where the arm sits on the base (when the layout was solved)
  int mount_searched = 0;    // which of the deck's mounts was taken, 1-based (0: the world's or
                             // --base-mount's kept)
  int mount_tried = 0;       // the deck's mounts laid out
  double riser = 0.0;        // the mount's height above the world's (m): a riser's
  std::string why_moved;     // what stopped the task at the world's mount, when it moved
  bool start_given = false;  // the start configuration --initial-q's, not solved
  std::vector<std::string> lumped;   // the links lumped onto the tool link
  double lumped_mass = 0.0;          // their mass (kg)
  std::string tool;                  // the tool link
  bool hand_found = false;           // the tool link found as the link holding a hand's fingers
  std::vector<std::string> fingers;  // the hand's moving joints, lumped at default positions
  double tool_axis_angle = 0.0;      // of the tool link's z from the last joint's axis (rad)
  double tool_offset = 0.0;          // mmbench's tool along the tool link's z (m): past the hand
  double armature = 0.0;             // on every moving joint (kg m^2; kg)
  std::vector<double> kp, kd;        // the scenario's hold gains (when it was written)
  TaskLimits limits;                 // the task's peaks against the rated limits, its scaling
  TaskGains task_gains;              // its task-space gains, fitted to the arm (when written)
  // what became of the URDF's joint <dynamics>, or with none the task's friction that applies
  std::string dynamics;
  // the moving joints whose URDF gives no effort limit (or 0: taken as 1000 N m, the largest a
  // scenario takes) or no velocity limit (or 0: taken as the scenario's default), for the report
  std::vector<std::string> no_effort, no_velocity;
  // the links whose inertia was made physical (LinkInertia), with the deficit (kg m^2)
  std::vector<std::pair<std::string, double>> raised_inertias;
};

// Writes the output directory, which appears only once complete. Throws InputError naming the
// URDF (or the option) and the offending link or joint.
ImportSummary ImportUrdf(const ImportOptions& options);

}  // namespace mmbench
