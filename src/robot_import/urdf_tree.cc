#include "robot_import/urdf_tree.h"

#include <fstream>
#include <sstream>

#include "config/problems.h"
#include "model/urdf_chain.h"
#include "model/urdf_parse.h"

namespace mmbench {
namespace {

// names of mmbench's own bodies and joints in the scene, and of the nominal model's tool link
const std::set<std::string> kReservedNames = {"arm_base", "mir_base", "tool",    "tool_center",
                                              "base_x",   "base_y",   "base_yaw"};

bool Moving(const urdf::Joint& joint) { return joint.type != urdf::Joint::FIXED; }

// whether `link` is moved by its joint or a moving joint lies below it
bool InMovingChain(const urdf::Link& link) {
  if (link.parent_joint && Moving(*link.parent_joint)) return true;
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    if (InMovingChain(*child)) return true;
  }
  return false;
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
  std::ifstream in(path);
  if (!in) fail("cannot open the URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  urdf::ModelInterfaceSharedPtr model = ParseUrdf(text.str(), path);
  for (const auto& [name, joint] : model->joints_) {
    const int t = joint->type;
    if (t != urdf::Joint::REVOLUTE && t != urdf::Joint::CONTINUOUS && t != urdf::Joint::PRISMATIC &&
        t != urdf::Joint::FIXED) {
      fail("joint '" + name + "' has an unsupported type (supported: " + kSupportedJointTypes +
           ")");
    }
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

  // follow the moving chain from the root: at most one child may lead on to a moving joint
  urdf::LinkConstSharedPtr link = arm.model->getRoot();
  arm.root = link->name;
  for (;;) {
    urdf::LinkConstSharedPtr next;
    for (const urdf::LinkSharedPtr& child : link->child_links) {
      if (!InMovingChain(*child)) continue;
      if (next) {
        fail("link '" + link->name + "' branches into two moving chains (through joints '" +
             next->parent_joint->name + "' and '" + child->parent_joint->name +
             "'); mmbench imports one serial chain");
      }
      next = child;
    }
    if (!next) break;
    if (Moving(*next->parent_joint)) {
      arm.moving_joints.push_back(next->parent_joint);
      if (!next->inertial || !(next->inertial->mass > 0.0)) {
        fail("link '" + next->name + "' is moved by joint '" + next->parent_joint->name +
             "' but has no mass (<inertial>); MuJoCo cannot simulate a massless moving body");
      }
    }
    link = next;
  }
  if (arm.moving_joints.empty()) fail("the URDF has no moving joint");

  // the tool link: the end of the moving chain, or a link fixed below it
  arm.tool = tool_link.empty() ? link->name : tool_link;
  urdf::LinkConstSharedPtr tool = arm.model->getLink(arm.tool);
  if (!tool) fail("no link named '" + arm.tool + "' (--tool-link)");
  urdf::LinkConstSharedPtr up = tool;
  while (up && up != link) up = up->getParent();
  if (!up) {
    fail("link '" + arm.tool + "' is not at the end of the moving chain (link '" + link->name +
         "' or a link fixed below it): joint '" + arm.moving_joints.back()->name +
         "' would move the tool without being part of the arm");
  }
  CollectBelow(*tool, arm.dropped_links);

  for (const auto& [name, l] : arm.model->links_) {
    if (arm.Kept(*l) && kReservedNames.count(name)) {
      fail("link '" + name + "' has a name that mmbench's scene uses itself");
    }
  }
  for (const auto& [name, j] : arm.model->joints_) {
    if (kReservedNames.count(name)) {
      fail("joint '" + name + "' has a name that mmbench's scene uses itself");
    }
  }
  return arm;
}

double EffortLimit(const urdf::Joint& joint) {
  return joint.limits && joint.limits->effort > 0.0 ? joint.limits->effort : 1000.0;
}

}  // namespace mmbench
