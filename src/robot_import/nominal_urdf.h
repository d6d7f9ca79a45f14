// The controllers' nominal model of an imported arm: the input URDF without its mesh geometry
// (the nominal model needs kinematics and inertia only) and without the links below the tool
// link (whose mass the tool link carries instead), plus mmbench's tool as the fixed link
// tool_center, placed as in the scene.
#pragma once

#include <string>

#include "robot_import/mjcf_writer.h"
#include "robot_import/urdf_tree.h"

namespace mmbench {

// Writes the nominal URDF of `arm` (read again from arm.source) to `path`.
void WriteNominalUrdf(const ArmTree& arm, const ToolSpec& tool, const std::string& path);

}  // namespace mmbench
