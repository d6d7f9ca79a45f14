#include "robot_import/import.h"

#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "config/problems.h"
#include "config/safe_name.h"
#include "config/yaml_writer.h"
#include "record/output_dir.h"
#include "record/write_file.h"
#include "robot_import/link_geoms.h"
#include "robot_import/mjcf_writer.h"
#include "robot_import/nominal_urdf.h"
#include "robot_import/urdf_tree.h"
#include "robot_import/xml_util.h"
#include "scenario/load.h"
#include "scene/scene.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;

void WriteScenario(const ArmTree& arm, const std::vector<double>& initial_q,
                   const std::string& path) {
  std::vector<double> q = initial_q, limits;
  q.resize(arm.moving_joints.size(), 0.0);
  for (const urdf::JointConstSharedPtr& j : arm.moving_joints) limits.push_back(EffortLimit(*j));
  YAML::Emitter y;
  y << YAML::Comment("The robot " + arm.model->getName() +
                     " imported by mmbench import-urdf from " + arm.source +
                     ":\nthe default scenario (joint PD hold of initial_q, base still) "
                     "on it; every value not given\nhere takes its default (mmbench run writes "
                     "them all into scenario.resolved.yaml).");
  y << YAML::BeginMap << YAML::Key << "name" << YAML::Value << SafeName(arm.model->getName());
  y << YAML::Key << "description" << YAML::Value
    << "joint PD hold of the imported arm " + arm.model->getName();
  y << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "scene" << YAML::Value << "scene.xml"
    << YAML::Comment("mmbench's world with this arm");
  y << YAML::Key << "nominal_urdf" << YAML::Value << "robot.urdf"
    << YAML::Comment("the controllers' nominal model");
  y << YAML::Key << "nominal_root_link" << YAML::Value << arm.root
    << YAML::Comment("its link at the mount");
  const auto numbers = [&](const char* key, const std::vector<double>& xs, const char* comment) {
    y << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double x : xs) y << FormatDouble(x);
    y << YAML::EndSeq << YAML::Comment(comment);
  };
  numbers("initial_q", q, "start configuration (rad; m for prismatic joints)");
  numbers("torque_limits", limits, "the URDF's effort limits (N m; N)");
  y << YAML::EndMap << YAML::EndMap;
  WriteFileAtomic(path, std::string(y.c_str()) + "\n");
}

}  // namespace

ImportSummary ImportUrdf(const ImportOptions& o) {
  const ArmTree arm = ReadArmTree(o.urdf, o.tool_link);
  const int n = static_cast<int>(arm.moving_joints.size());
  if (!o.initial_q.empty() && static_cast<int>(o.initial_q.size()) != n) {
    throw InputError({"<command line>", 0, 0}, "--initial-q",
                     "needs " + std::to_string(n) + " values (one per moving joint), got " +
                         std::to_string(o.initial_q.size()));
  }
  const std::vector<PendingGeom> pending =
      CollectGeoms(*arm.model, arm.source, o.packages, arm.dropped_links, true);
  tinyxml2::XMLDocument world;
  LoadXml(world, o.world);
  const ToolSpec tool = ReadTool(world, o.world);

  OutputDir out(o.out, {"import-urdf", o.force});
  const fs::path staging = fs::path(out.File("scene.xml")).parent_path();
  fs::create_directories(staging / "meshes");
  ImportSummary summary;
  summary.robot = arm.model->getName();
  summary.moving_joints = n;
  const ArmGeometry geometry =
      ConvertGeoms(pending, (staging / "meshes").string(), summary.mesh_files);
  ReplaceArm(world, o.world, arm, geometry, o.base_mount);
  SetHeaderComment(world, "\n  Written by mmbench import-urdf from " + o.urdf + ": the world of " +
                              o.world + "\n  (see its comments) with its arm replaced by " +
                              summary.robot +
                              ". Links are bodies, the URDF's\n  visuals geoms of "
                              "class arm_visual, its collisions geoms of class arm_collision.\n");
  SaveXml(world, out.File("scene.xml"));
  WriteNominalUrdf(arm, tool, out.File("robot.urdf"));

  char error[1024] = "";
  mjModel* m = mj_loadXML(out.File("scene.xml").c_str(), nullptr, error, sizeof(error));
  if (!m) {
    throw InputError({o.urdf, 0, 0}, "",
                     std::string("the imported arm does not load in MuJoCo: ") + error);
  }
  mj_deleteModel(m);
  summary.scenario = n == SceneIndex::kArmDof;
  if (summary.scenario) {
    WriteScenario(arm, o.initial_q, out.File("scenario.yaml"));
    const Scene check(LoadScenario(out.File("scenario.yaml")));  // what mmbench run will load
  }
  out.Commit();
  return summary;
}

}  // namespace mmbench
