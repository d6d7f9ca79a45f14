#include "robot_import/urdf_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "config/problems.h"
#include "config/read_file.h"
#include "model/urdf_chain.h"
#include "model/urdf_parse.h"
#include "robot_import/rigid_body.h"
#include "robot_import/urdf_values.h"

namespace mmbench {
namespace {

// names of mmbench's own bodies and joints in the scene, and of the nominal model's tool link
const std::set<std::string> kReservedNames = {"arm_base", "mir_base", "tool",    "tool_center",
                                              "base_x",   "base_y",   "base_yaw"};

bool Moving(const urdf::Joint& joint) { return joint.type != urdf::Joint::FIXED; }

// whether `link` is moved by its joint or a moving joint lies below it, outside `skipped`
bool InMovingChain(const urdf::Link& link, const std::set<std::string>& skipped) {
  if (skipped.count(link.name)) return false;
  if (link.parent_joint && Moving(*link.parent_joint)) return true;
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    if (InMovingChain(*child, skipped)) return true;
  }
  return false;
}

// DefaultPosition, `depth` mimic steps in: urdfdom does not check mimics for cycles
double DefaultPositionOf(const urdf::ModelInterface& model, const urdf::Joint& joint, int depth) {
  double q = 0.0;
  if (joint.mimic && depth < 16) {
    if (const urdf::JointConstSharedPtr source = model.getJoint(joint.mimic->joint_name)) {
      q = joint.mimic->multiplier * DefaultPositionOf(model, *source, depth + 1) +
          joint.mimic->offset;
    }
  }
  if (joint.type != urdf::Joint::CONTINUOUS && joint.limits &&
      joint.limits->lower < joint.limits->upper) {
    q = std::clamp(q, joint.limits->lower, joint.limits->upper);
  }
  return q;
}

// whether the moving joints below `link` are a hand's, not the arm's: they branch into two or
// more moving chains before any moving joint (a hand's fingers), or there are none
bool HoldsHand(const urdf::Link& link) {
  std::vector<const urdf::Link*> moving;
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    if (InMovingChain(*child, {})) moving.push_back(child.get());
  }
  if (moving.size() != 1) return true;
  return !Moving(*moving[0]->parent_joint) && HoldsHand(*moving[0]);
}

// whether the branch from `link` (through its moving joint) is a finger (kFingerTravel)
bool IsFinger(const urdf::Link& link, double& mass) {
  const urdf::Joint& j = *link.parent_joint;
  if (Moving(j) && !j.mimic) {
    const double travel = j.type == urdf::Joint::CONTINUOUS || !j.limits
                              ? std::numeric_limits<double>::infinity()
                              : j.limits->upper - j.limits->lower;
    if (travel > (j.type == urdf::Joint::PRISMATIC ? kFingerTravel : kFingerAngle)) return false;
  }
  if (link.inertial) mass += link.inertial->mass;
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    if (!IsFinger(*child, mass)) return false;
  }
  return mass <= kFingerMass;
}

// the links below `link` whose joint is the first moving joint on their way down
void FirstMoving(const urdf::Link& link, std::vector<const urdf::Link*>& out) {
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    if (Moving(*child->parent_joint)) {
      out.push_back(child.get());
    } else {
      FirstMoving(*child, out);
    }
  }
}

// whether `link` holds a hand (kFingerTravel): every moving joint below it is a finger's, two or
// more fingers, and they branch off at it, not below a single fixed child
bool HoldsFingers(const urdf::Link& link) {
  std::vector<const urdf::Link*> first;
  FirstMoving(link, first);
  if (first.size() < 2) return false;
  for (const urdf::Link* f : first) {
    double mass = 0.0;
    if (!IsFinger(*f, mass)) return false;
  }
  std::vector<const urdf::Link*> on;  // the children that lead on to a moving joint
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    if (InMovingChain(*child, {})) on.push_back(child.get());
  }
  return on.size() > 1 || Moving(*on.front()->parent_joint);
}

// the root and the links fixed to it, folded onto the root
void FoldMount(const urdf::Link& link, const Eigen::Isometry3d& X_RL, ArmTree& arm) {
  arm.folded[link.name] = {arm.root, X_RL};
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    if (!Moving(*child->parent_joint)) {
      FoldMount(*child, X_RL * JointPose(*child->parent_joint, 0.0), arm);
    }
  }
}

// the links below the tool link, at their joints' default positions, lumped onto it
void FoldBelowTool(const urdf::Link& link, const Eigen::Isometry3d& X_TL, ArmTree& arm) {
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    if (child->name == kToolCenterLink) continue;
    const urdf::Joint& j = *child->parent_joint;
    const Eigen::Isometry3d X_TC = X_TL * JointPose(j, DefaultPosition(*arm.model, j));
    if (Moving(j)) arm.fingers.push_back(j.name);
    arm.folded[child->name] = {arm.tool, X_TC};
    arm.lumped.push_back(child->name);
    FoldBelowTool(*child, X_TC, arm);
  }
}

// the last link of the chain of single fixed children from `link` (mmbench's tool_center aside)
const urdf::Link& UnbranchedEnd(const urdf::Link& link) {
  std::vector<urdf::LinkSharedPtr> children;
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    if (child->name != kToolCenterLink) children.push_back(child);
  }
  if (children.size() != 1 || Moving(*children.front()->parent_joint)) return link;
  return UnbranchedEnd(*children.front());
}

// kFlangeFrame below `link` through fixed joints only, or null
const urdf::Link* FlangeFrameBelow(const urdf::Link& link) {
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    if (Moving(*child->parent_joint)) continue;
    if (child->name == kFlangeFrame) return child.get();
    if (const urdf::Link* flange = FlangeFrameBelow(*child)) return flange;
  }
  return nullptr;
}

// The pose of `below` in the frame of `link`, which it lies below (its joints at 0).
Eigen::Isometry3d PoseBelow(const urdf::Link& link, const urdf::Link& below) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (const urdf::Link* l = &below; l && l != &link; l = l->getParent().get()) {
    X = JointPose(*l->parent_joint, 0.0) * X;
  }
  return X;
}

void CollectBelow(const urdf::Link& link, std::set<std::string>& names) {
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    names.insert(child->name);
    CollectBelow(*child, names);
  }
}

}  // namespace

urdf::ModelInterfaceSharedPtr ParseUrdfFile(const std::string& path) {
  const auto fail = [&](const std::string& message) {
    throw InputError({path, 0, 0}, "", message);
  };
  std::string why;
  const std::optional<std::string> text = ReadFileText(path, &why);
  if (!text) fail("cannot open the URDF file: " + why);
  CheckNotXacro(*text, path);
  CheckUrdfNumbers(*text, path);
  urdf::ModelInterfaceSharedPtr model = ParseUrdf(*text, path);
  for (const auto& [name, joint] : model->joints_) {
    const int t = joint->type;
    if (t != urdf::Joint::REVOLUTE && t != urdf::Joint::CONTINUOUS && t != urdf::Joint::PRISMATIC &&
        t != urdf::Joint::FIXED) {
      fail("joint '" + name + "' has an unsupported type (supported: " + kSupportedJointTypes +
           ")");
    }
  }
  CheckUrdfValues(*model, path);
  // the tree's depth, counted without recursion, before anything walks it recursively
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> open{{model->getRoot(), 1}};
  while (!open.empty()) {
    const auto [link, depth] = open.back();
    open.pop_back();
    if (depth > kMaxTreeDepth) {
      fail("its tree of links is deeper than " + std::to_string(kMaxTreeDepth) + " (at link '" +
           link->name + "'): mmbench imports no tree that deep");
    }
    for (const urdf::LinkSharedPtr& child : link->child_links) open.push_back({child, depth + 1});
  }
  return model;
}

ArmTree ReadArmTree(const std::string& path, const std::string& tool_link) {
  const auto fail = [&](const std::string& message) {
    throw InputError({path, 0, 0}, "", message);
  };
  ArmTree arm;
  arm.source = path;
  arm.model = ParseUrdfFile(path);

  // below a given tool link that holds a hand, anything goes: it is lumped
  std::set<std::string> below_tool;
  if (!tool_link.empty()) {
    const urdf::LinkConstSharedPtr tool = arm.model->getLink(tool_link);
    if (!tool) fail("no link named '" + tool_link + "' (--tool-link)");
    if (HoldsHand(*tool)) CollectBelow(*tool, below_tool);
  }

  // follow the moving chain from the root: at most one child may lead on to a moving joint
  urdf::LinkConstSharedPtr link = arm.model->getRoot();
  arm.root = link->name;
  for (;;) {
    if (tool_link.empty() && HoldsFingers(*link)) {  // the hand: its link is the tool link
      arm.hand_found = true;
      break;
    }
    urdf::LinkConstSharedPtr next;
    for (const urdf::LinkSharedPtr& child : link->child_links) {
      if (!InMovingChain(*child, below_tool)) continue;
      if (next) {
        fail("link '" + link->name + "' branches into two moving chains (through joints '" +
             next->parent_joint->name + "' and '" + child->parent_joint->name +
             "'); mmbench imports one serial chain" +
             (tool_link.empty() ? " (a hand's fingers? --tool-link HAND lumps everything below "
                                  "HAND onto it)"
                                : ""));
      }
      next = child;
    }
    if (!next) break;
    if (Moving(*next->parent_joint)) {
      if (const urdf::JointMimicSharedPtr& mimic = next->parent_joint->mimic) {
        fail("joint '" + next->parent_joint->name + "' mimics joint '" + mimic->joint_name +
             "': mmbench imports no mimic joint in the arm's chain (one below the tool link is "
             "lumped onto it)");
      }
      arm.moving_joints.push_back(next->parent_joint);
      if (!next->inertial || !(next->inertial->mass > 0.0)) {
        fail("link '" + next->name + "' is moved by joint '" + next->parent_joint->name +
             "' but has no mass (<inertial>); MuJoCo cannot simulate a massless moving body");
      }
    }
    link = next;
  }
  if (arm.moving_joints.empty()) fail("the URDF has no moving joint");

  // the tool link: the hand's; the flange frame tool0; the end of the moving chain and the links
  // fixed below it while they do not branch (a flange frame past the last joint, as Kinova's
  // end_effector_link); or the one given
  const urdf::Link* flange = arm.hand_found ? nullptr : FlangeFrameBelow(*link);
  arm.tool = !tool_link.empty() ? tool_link : flange ? flange->name : UnbranchedEnd(*link).name;
  urdf::LinkConstSharedPtr tool = arm.model->getLink(arm.tool);
  if (!tool) fail("no link named '" + arm.tool + "' (--tool-link)");
  urdf::LinkConstSharedPtr up = tool;
  while (up && up != link) up = up->getParent();
  if (!up) {
    fail("link '" + arm.tool + "' is not at the end of the moving chain (link '" + link->name +
         "' or a link fixed below it): joint '" + arm.moving_joints.back()->name +
         "' would move the tool without being part of the arm (below the tool link, mmbench "
         "lumps a hand only: moving joints that branch into two or more chains)");
  }
  CollectBelow(*tool, arm.dropped_links);
  FoldMount(*arm.model->getRoot(), Eigen::Isometry3d::Identity(), arm);
  FoldBelowTool(*tool, Eigen::Isometry3d::Identity(), arm);
  double finger_z = 0.0;  // the fingers' links along the tool link's z, summed
  for (const std::string& j : arm.fingers) {
    finger_z += arm.folded.at(arm.model->getJoint(j)->child_link_name).pose.translation().z();
  }
  if (finger_z < 0.0) arm.tool_side = -1;
  {
    const urdf::Joint& last = *arm.moving_joints.back();
    const Eigen::Vector3d axis(last.axis.x, last.axis.y, last.axis.z);
    const Eigen::Vector3d z =
        PoseBelow(*arm.model->getLink(last.child_link_name), *tool).linear().col(2);
    arm.tool_axis_angle = std::acos(std::min(1.0, std::abs(axis.normalized().dot(z))));
  }

  for (const auto& [name, l] : arm.model->links_) {
    if (arm.Kept(*l) && kReservedNames.count(name)) {
      fail("link '" + name + "' has a name that mmbench's scene uses itself");
    }
  }
  for (const auto& [name, j] : arm.model->joints_) {
    if (!arm.dropped_links.count(j->child_link_name) && kReservedNames.count(name)) {
      fail("joint '" + name + "' has a name that mmbench's scene uses itself");
    }
  }
  // MuJoCo's world body is "world": a link of that name with a body of its own is renamed
  for (const auto& [name, l] : arm.model->links_) {
    if (name != "world" || !arm.Kept(*l) || arm.folded.count(name)) continue;
    std::string body = "world_link";
    while (arm.model->links_.count(body)) body += "_";
    arm.renamed[name] = body;
  }
  return arm;
}

double EffortLimit(const urdf::Joint& joint) {
  return joint.limits && joint.limits->effort > 0.0 ? joint.limits->effort : 1000.0;
}

double DefaultPosition(const urdf::ModelInterface& model, const urdf::Joint& joint) {
  return DefaultPositionOf(model, joint, 0);
}

RigidInertia BodyInertia(const ArmTree& arm, const std::string& link) {
  RigidInertia sum;
  if (!arm.folded.count(link)) sum = LinkInertia(*arm.model->getLink(link));
  for (const auto& [name, f] : arm.folded) {
    if (f.onto == link) sum = Sum(sum, Moved(LinkInertia(*arm.model->getLink(name)), f.pose));
  }
  return sum;
}

}  // namespace mmbench
