#include "support/twin.h"

#include <iomanip>
#include <kdl/frames.hpp>
#include <sstream>
#include <vector>

#include "model/urdf_chain.h"
#include "scenario/load.h"
#include "scene/scene.h"

namespace mmbench::testing {
namespace {

std::string Rpy(const mjtNum* quat) {
  double r, p, y;
  KDL::Rotation::Quaternion(quat[1], quat[2], quat[3], quat[0]).GetRPY(r, p, y);
  std::ostringstream s;
  s << std::setprecision(17) << r << ' ' << p << ' ' << y;
  return s.str();
}

std::string Xyz(const mjtNum* v) {
  std::ostringstream s;
  s << std::setprecision(17) << v[0] << ' ' << v[1] << ' ' << v[2];
  return s.str();
}

}  // namespace

Scenario DefaultScenario(const std::vector<std::string>& overrides) {
  return LoadScenarioText("", "<defaults>", ".", overrides);
}

std::string TwinUrdf(const Scene& scene) {
  const mjModel* m = scene.model();
  const int root = scene.index().body_arm_base;
  const int tool = mj_name2id(m, mjOBJ_BODY, "tool");
  const int site = mj_name2id(m, mjOBJ_SITE, "tool_center");
  std::vector<int> bodies;  // root excluded, tool included, root first
  for (int b = tool; b != root; b = m->body_parentid[b]) bodies.insert(bodies.begin(), b);

  const auto name = [&](int b) {
    return b == root ? std::string("base_link") : std::string(mj_id2name(m, mjOBJ_BODY, b));
  };
  std::ostringstream u;
  u << std::setprecision(17) << "<robot name=\"twin\">\n<link name=\"base_link\"/>\n";
  for (int b : bodies) {
    u << "<link name=\"" << name(b) << "\"><inertial><mass value=\"" << m->body_mass[b]
      << "\"/><origin xyz=\"" << Xyz(m->body_ipos + 3 * b) << "\" rpy=\""
      << Rpy(m->body_iquat + 4 * b) << "\"/><inertia ixx=\"" << m->body_inertia[3 * b]
      << "\" iyy=\"" << m->body_inertia[3 * b + 1] << "\" izz=\"" << m->body_inertia[3 * b + 2]
      << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n";
    const bool moving = m->body_jntnum[b] == 1;
    u << "<joint name=\""
      << (moving ? mj_id2name(m, mjOBJ_JOINT, m->body_jntadr[b]) : name(b) + "_fixed")
      << "\" type=\"" << (moving ? "revolute" : "fixed") << "\"><parent link=\""
      << name(m->body_parentid[b]) << "\"/><child link=\"" << name(b) << "\"/><origin xyz=\""
      << Xyz(m->body_pos + 3 * b) << "\" rpy=\"" << Rpy(m->body_quat + 4 * b) << "\"/>";
    if (moving) {
      u << "<axis xyz=\"" << Xyz(m->jnt_axis + 3 * m->body_jntadr[b])
        << "\"/><limit lower=\"-7\" upper=\"7\" effort=\"150\" velocity=\"3\"/>";
    }
    u << "</joint>\n";
  }
  u << "<link name=\"tool_center\"/><joint name=\"tool_center_fixed\" type=\"fixed\"><parent "
       "link=\""
    << name(tool) << "\"/><child link=\"tool_center\"/><origin xyz=\""
    << Xyz(m->site_pos + 3 * site) << "\" rpy=\"" << Rpy(m->site_quat + 4 * site)
    << "\"/></joint>\n</robot>\n";
  return u.str();
}

DataPtr StartState(const mjModel* m, const Scene& scene, const Scenario& scenario) {
  DataPtr d(mj_makeData(m));
  for (int i = 0; i < scene.index().arm_joints(); ++i) {
    d->qpos[scene.index().arm_qpos[i]] = scenario.robot.initial_q[i];
  }
  mj_forward(m, d.get());
  return d;
}

NominalModelOptions TwinOptions(const Scene& scene) {
  NominalModelOptions o;
  for (int dof : scene.index().arm_dof) o.armature.push_back(scene.model()->dof_armature[dof]);
  return o;
}

NominalModel TwinModel(const Scene& scene) {
  return NominalModel(ChainFromUrdf(TwinUrdf(scene), "twin", "base_link", "tool_center"),
                      TwinOptions(scene));
}

}  // namespace mmbench::testing
