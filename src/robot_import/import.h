// mmbench import-urdf: a ROS-style URDF (meshes in any format assimp reads) turned into what
// mmbench runs: DIR/scene.xml (mmbench's world with this arm), DIR/meshes/ (binary STL),
// DIR/robot.urdf (the controllers' nominal model) and, for a 6-joint arm, DIR/scenario.yaml.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "robot_import/mesh_convert.h"

namespace mmbench {

struct ImportOptions {
  std::string urdf;
  std::string out;
  bool force = false;     // --force: replace an existing output of mmbench
  std::string tool_link;  // "": the child link of the last moving joint
  PackagePaths packages;
  std::optional<std::array<double, 3>> base_mount;  // in the base frame; default: the world's
  std::vector<double> initial_q;                    // the scenario's; empty: zeros
  std::string world = std::string(MMBENCH_SOURCE_DIR) + "/models/scene.xml";
};

struct ImportSummary {
  std::string robot;  // the URDF's robot name
  int moving_joints = 0;
  int mesh_files = 0;     // STL files written
  bool scenario = false;  // whether DIR/scenario.yaml was written (6 moving joints)
};

// Writes the output directory, which appears only once complete. Throws InputError naming the
// URDF (or the option) and the offending link or joint.
ImportSummary ImportUrdf(const ImportOptions& options);

}  // namespace mmbench
