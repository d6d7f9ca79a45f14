// The arm of a URDF as mmbench imports it: the moving joints form one serial chain from the root
// link to the tool link (fixed branches such as sensor frames are kept). The root and the links
// fixed to it are folded into the mount; the links below the tool link (a hand and its fingers,
// at their default positions) are lumped onto the tool link, whose body carries their mass.
#pragma once

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <Eigen/Geometry>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "robot_import/rigid_body.h"

namespace mmbench {

// A link without a body of its own: its frame in the frame of the link whose body carries it.
struct FoldedLink {
  std::string onto;  // the root link (the mount body arm_base) or the tool link
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

// The link named so below the tool link is mmbench's own tool (as in models/ur5e_nominal.urdf):
// left out with its subtree, not lumped, since the scene's tool takes its place.
inline constexpr const char* kToolCenterLink = "tool_center";
// The flange frame of ROS-Industrial's descriptions (REP 199): at the centre of the arm's
// mounting flange, its z out of the flange. Fixed below the end of the moving chain, even beside
// other fixed links (UR's ee_link), it is the tool link when none is given.
inline constexpr const char* kFlangeFrame = "tool0";
// A tool link whose z, the side mmbench's tool points along, is farther than this from the last
// moving joint's axis (rad) is reported: a flange turns about the last joint.
inline constexpr double kToolAxisTolerance = 0.01;
// The deepest tree of links imported (a published arm with its hand is a few dozen deep).
inline constexpr int kMaxTreeDepth = 256;

// A finger: a branch below the arm's chain through a moving joint whose moving joints are all a
// mimic or of small travel (a prismatic joint up to kFingerTravel, a revolute one up to
// kFingerAngle) and whose links weigh kFingerMass or less in all. A link at which two or more
// fingers branch off (directly or through fixed links), with no other moving joint below it,
// holds a hand: without --tool-link it is the tool link.
inline constexpr double kFingerTravel = 0.1;  // m
inline constexpr double kFingerAngle = 2.1;   // rad
inline constexpr double kFingerMass = 0.5;    // kg

struct ArmTree {
  urdf::ModelInterfaceSharedPtr model;
  std::string source;                                    // the URDF file, for messages
  std::string root;                                      // the root link: the arm's mount
  std::string tool;                                      // the link mmbench's tool is attached to
  std::vector<urdf::JointConstSharedPtr> moving_joints;  // root to tool
  std::set<std::string> dropped_links;                   // the links below the tool link
  std::vector<std::string> lumped;  // those lumped onto the tool link, in tree order
  // the root and the links fixed to it (onto the root), and the lumped links (onto the tool)
  std::map<std::string, FoldedLink> folded;
  std::map<std::string, std::string> renamed;  // link -> its body's name, where not the same
  std::vector<std::string> fingers;  // the moving joints lumped onto the tool link (a hand's)
  bool hand_found = false;           // the tool link found as the link that holds the fingers
  // the side of the tool link's z that mmbench's tool points along: +1, or -1 for a hand whose
  // fingers sit on its -z (Kinova's Jaco: the hand link's z points back into the arm)
  int tool_side = 1;
  double tool_axis_angle = 0.0;  // of the tool link's z from the last moving joint's axis (rad)
  // where mmbench's tool sits along that side of the tool link's z (m): with a hand, beyond its
  // collision geometry (ImportUrdf measures it), else at the tool link's origin
  double tool_offset = 0.0;

  bool Kept(const urdf::Link& link) const { return !dropped_links.count(link.name); }
  // the MJCF body of a kept link that is not folded: its name, "world" renamed (MuJoCo's own)
  std::string BodyName(const std::string& link) const {
    const auto it = renamed.find(link);
    return it == renamed.end() ? link : it->second;
  }
};

// Parses the URDF file at `path`; throws InputError naming it when it cannot, when a joint has a
// type other than revolute, continuous, prismatic or fixed (naming the joint), or when its tree
// is deeper than kMaxTreeDepth links.
urdf::ModelInterfaceSharedPtr ParseUrdfFile(const std::string& path);

// Parses the URDF file at `path` (ParseUrdfFile) and checks it as an arm to import: one chain of
// moving joints (no mimic joint) from the root to the tool link, mass on every moving link, no
// name that mmbench's scene uses itself. `tool_link` "" picks the link that holds a hand
// (kFingerTravel), else kFlangeFrame fixed below the last moving joint's link, else that link
// followed along fixed joints while they do not branch (a flange frame past it), and measures
// the angle of its z from the last moving joint's axis; below a given tool link, anything goes
// (moving and mimic joints: lumped). Throws InputError naming the file and the offending link or
// joint.
ArmTree ReadArmTree(const std::string& path, const std::string& tool_link);

// The effort limit of a moving joint (N m or N): the URDF's, or when it gives none 1000, the
// largest torque limit a scenario takes.
double EffortLimit(const urdf::Joint& joint);

// The position of a joint below the tool link at which it is lumped: 0 within its limits (the
// nearer limit when 0 lies outside them); a mimic joint follows its joint's.
double DefaultPosition(const urdf::ModelInterface& model, const urdf::Joint& joint);

// The mass of the body of `link` (the root's: the mount's) in its frame: the link's own, and
// that of the links folded onto it (FoldedLink), summed by the parallel-axis theorem.
RigidInertia BodyInertia(const ArmTree& arm, const std::string& link);

}  // namespace mmbench
