// The arm of a URDF as mmbench imports it: the moving joints form one serial chain from the root
// link to the tool link (fixed branches such as sensor frames are kept); links below the tool
// link are left out, since mmbench's tool takes their place.
#pragma once

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <set>
#include <string>
#include <vector>

namespace mmbench {

struct ArmTree {
  urdf::ModelInterfaceSharedPtr model;
  std::string source;                                    // the URDF file, for messages
  std::string root;                                      // the root link: the arm's mount
  std::string tool;                                      // the link mmbench's tool is attached to
  std::vector<urdf::JointConstSharedPtr> moving_joints;  // root to tool
  std::set<std::string> dropped_links;                   // the links below the tool link

  bool Kept(const urdf::Link& link) const { return !dropped_links.count(link.name); }
};

// Parses the URDF file at `path`; throws InputError naming it when it cannot, or when a joint
// has a type other than revolute, continuous, prismatic or fixed (naming the joint).
urdf::ModelInterfaceSharedPtr ParseUrdfFile(const std::string& path);

// Parses the URDF file at `path` (ParseUrdfFile) and checks it as an arm to import: one chain of
// moving joints, mass on every moving link, no name that mmbench's scene uses itself.
// `tool_link` "" picks the child link of the last moving joint. Throws InputError naming the file
// and the offending link or joint.
ArmTree ReadArmTree(const std::string& path, const std::string& tool_link);

// The effort limit of a moving joint (N m or N): the URDF's, or when it gives none 1000, the
// largest torque limit a scenario takes.
double EffortLimit(const urdf::Joint& joint);

}  // namespace mmbench
