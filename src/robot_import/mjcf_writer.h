// The imported arm as MJCF, written into mmbench's world (models/scene.xml read as a DOM): links
// become bodies (fixed joints: nested bodies without joints; the root and its fixed links the
// mount body arm_base; the links lumped onto the tool link none), moving joints hinges or slides
// with one <joint>_motor each, visuals and collisions geoms; mmbench's tool sits on the tool link.
#pragma once

#include <tinyxml2.h>
#include <urdf_model/pose.h>

#include <Eigen/Geometry>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "robot_import/urdf_tree.h"

namespace mmbench {

// One geom of a link, in the link's frame.
struct ImportedGeom {
  enum class Type { kBox, kCylinder, kSphere, kMesh };
  Type type = Type::kMesh;
  std::array<double, 3> size{};  // MuJoCo's: half extents; radius, half length; radius
  std::string mesh_file;         // kMesh: the STL, relative to the scene file
  urdf::Pose origin;
  std::optional<std::array<double, 4>> rgba;
};

struct LinkGeoms {
  std::vector<ImportedGeom> visual, collision;
};
using ArmGeometry = std::map<std::string, LinkGeoms>;  // by link name

// mmbench's tool as the world defines it (body `tool`), in its own frame {T}.
struct ToolSpec {
  double mass = 0.0;
  std::array<double, 3> com{}, diag_inertia{};
  std::array<double, 3> centre{};  // the site tool_center
};
// The tool frame in the tool link's frame: tool_offset along the tool link's z on the side
// ArmTree::tool_side, turned by pi about z (z kept) as the UR5e's tool0 to tool_center in
// models/ur5e_nominal.urdf, and on the -z side first by pi about x.
Eigen::Isometry3d ToolInToolLink(const ArmTree& arm);

// Reads the tool body of `world`; throws InputError naming `world_file` if it has none.
ToolSpec ReadTool(tinyxml2::XMLDocument& world, const std::string& world_file);

// Where the arm of `world` (body arm_base) sits in its parent's frame; throws InputError naming
// `world_file` if it has none.
std::array<double, 3> WorldMount(tinyxml2::XMLDocument& world, const std::string& world_file);

// Replaces the arm of `world` (body arm_base, its subtree, its default class and class arm_visual,
// the meshes only it uses, the motors of its joints) by `arm`, mounted at `base_mount` in the
// base's frame (default: where the world's arm sits; above that, on a riser: a cylinder of the
// base, kRiserRadius, from the world's mount up to it), with `armature` (kg m^2; kg) on every
// moving joint and mmbench's tool on the tool link, and adds the mesh assets of `geometry` (keyed
// by the link whose body carries them; the root's go on arm_base). The root and the links fixed
// to it are arm_base itself.
inline constexpr double kRiserRadius = 0.06;  // m: the UR5e's base link's
void ReplaceArm(tinyxml2::XMLDocument& world, const std::string& world_file, const ArmTree& arm,
                const ArmGeometry& geometry, const std::optional<std::array<double, 3>>& base_mount,
                double armature);

// Adds the visuals of `geometry` (keyed by body name, posed in those bodies' frames) to the
// bodies of `world` as geoms of class arm_visual (group 2, no contact, no mass), with their mesh
// assets, in place of the geoms of that class it has (a scene dressed before) and the meshes only
// they used. Throws InputError naming `world_file` if it lacks a body.
void AddVisuals(tinyxml2::XMLDocument& world, const std::string& world_file,
                const ArmGeometry& geometry);

// Makes the files that `world` names (meshes, skins, height fields, textures, includes) absolute
// paths, resolved as MuJoCo does from the folder of `world_file` and the compiler's meshdir and
// texturedir, and drops those two, so that a copy elsewhere loads the same files and finds its
// own meshes/ beside it. (Files named inside included files are not rebased.)
void RebaseAssetFiles(tinyxml2::XMLDocument& world, const std::string& world_file);

}  // namespace mmbench
