#include "robot_import/import.h"

#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>

#include "config/problems.h"
#include "config/safe_name.h"
#include "config/yaml_writer.h"
#include "model/nominal_model.h"
#include "record/output_dir.h"
#include "record/write_file.h"
#include "robot_import/hand_reach.h"
#include "robot_import/link_geoms.h"
#include "robot_import/mjcf_writer.h"
#include "robot_import/mount_search.h"
#include "robot_import/nominal_urdf.h"
#include "robot_import/rigid_body.h"
#include "robot_import/task_limits.h"
#include "robot_import/urdf_tree.h"
#include "robot_import/xml_util.h"
#include "scenario/load.h"
#include "scenario/scenario.h"
#include "scene/scene.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;

// The scenario's joint friction and damping from the URDF's <dynamics>: mmbench run applies one
// value of each to every arm joint, so a common value is taken as it is, differing ones by their
// largest; none given: URDF's defaults for an absent <dynamics>, 0 and 0. Returns what it did,
// "" for none given.
std::string JointDynamics(const ArmTree& arm, double& damping, double& friction) {
  std::set<double> d, f;
  for (const urdf::JointConstSharedPtr& j : arm.moving_joints) {
    d.insert(j->dynamics ? j->dynamics->damping : 0.0);
    f.insert(j->dynamics ? j->dynamics->friction : 0.0);
  }
  damping = friction = 0.0;
  if (std::none_of(arm.moving_joints.begin(), arm.moving_joints.end(),
                   [](const auto& j) { return static_cast<bool>(j->dynamics); })) {
    return "";
  }
  damping = std::clamp(*d.rbegin(), 0.0, kMaxJointDamping);  // within the scenario's ranges
  friction = std::clamp(*f.rbegin(), 0.0, kMaxJointFriction);
  return std::string(d.size() == 1 && f.size() == 1 ? "the joints' common" : "the largest") +
         " <dynamics> as robot.joint_damping " + FormatDouble(damping) +
         " N m s/rad and robot.joint_friction " + FormatDouble(friction) +
         " N m (scene.xml keeps each joint's own)";
}

std::vector<double> EffortLimits(const ArmTree& arm) {
  std::vector<double> limits;
  for (const urdf::JointConstSharedPtr& j : arm.moving_joints) limits.push_back(EffortLimit(*j));
  return limits;
}

// the URDF's velocity limits, where it gives them, else the scenario's default
std::vector<double> SpeedLimits(const ArmTree& arm) {
  std::vector<double> limits;
  for (const urdf::JointConstSharedPtr& j : arm.moving_joints) {
    limits.push_back(j->limits && j->limits->velocity > 0.0
                         ? std::min(j->limits->velocity, kMaxJointSpeedLimit)
                         : MetricsConfig().joint_speed_limits.front());
  }
  return limits;
}

void WriteHold(const ArmTree& arm, const std::vector<double>& q, const ImportSummary& summary,
               double damping, double friction,
               const std::string& path) {
  const std::vector<double> limits = EffortLimits(arm);
  YAML::Emitter y;
  y << YAML::Comment("The robot " + arm.model->getName() +
                     " imported by mmbench import-urdf from " + arm.source +
                     ":\na joint PD hold of initial_q (the wiping task's start), base still; "
                     "every value not given\nhere takes its default (mmbench run writes "
                     "them all into scenario.resolved.yaml).");
  y << YAML::BeginMap << YAML::Key << "name" << YAML::Value << SafeName(arm.model->getName());
  y << YAML::Key << "description" << YAML::Value
    << "joint PD hold of the imported arm " + arm.model->getName();
  const auto numbers = [&](const char* key, const std::vector<double>& xs, const char* comment) {
    y << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double x : xs) y << FormatDouble(x);
    y << YAML::EndSeq << YAML::Comment(comment);
  };
  y << YAML::Key << "robot" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "scene" << YAML::Value << "scene.xml"
    << YAML::Comment("mmbench's world with this arm");
  y << YAML::Key << "nominal_urdf" << YAML::Value << "robot.urdf"
    << YAML::Comment("the controllers' nominal model");
  y << YAML::Key << "nominal_root_link" << YAML::Value << arm.root
    << YAML::Comment("its link at the mount");
  numbers("initial_q", q, "start configuration (rad; m for prismatic joints)");
  numbers("torque_limits", limits, "the URDF's effort limits (N m; N)");
  y << YAML::Key << "joint_damping" << YAML::Value << FormatDouble(damping)
    << YAML::Comment("from the URDF's <dynamics damping>, 0 where none (N m s/rad)");
  y << YAML::Key << "joint_friction" << YAML::Value << FormatDouble(friction)
    << YAML::Comment("from the URDF's <dynamics friction>, 0 where none (N m)");
  y << YAML::EndMap;
  if (summary.armature > 0.0) {
    y << YAML::Key << "nominal" << YAML::Value << YAML::BeginMap;
    numbers("armature", std::vector<double>(q.size(), summary.armature),
            "the plant's (import-urdf --armature), so that the model is exact (kg m^2)");
    y << YAML::EndMap;
  }
  y << YAML::Key << "joint_pd" << YAML::Value << YAML::BeginMap;
  numbers("kp", summary.kp, "m_i wn^2, m_i = 1 / (M(initial_q)^-1)_ii, wn = 20 rad/s (N m/rad)");
  numbers("kd", summary.kd, "2 zeta wn m_i, zeta = 1 (N m s/rad)");
  y << YAML::EndMap << YAML::EndMap;
  WriteFileAtomic(path, std::string(y.c_str()) + "\n");
}

// The rule and the figures of the fitted task-space gains, for scenario.yaml's header.
std::string TaskGainsComment(const TaskGains& g) {
  const auto figures = [](const std::array<double, 6>& xs) {
    std::string text;
    for (double x : xs)
      text += (text.empty() ? "" : ", ") + FormatDouble(std::round(x * 1e4) / 1e4);
    return "[" + text + "]";
  };
  return "task_control.K_d and D_d fitted to the arm (docs/robot_import.md#gains): per task "
         "axis, the UR5e's\nnatural frequency at the paper's gains kept, K_i = K_paper,i r_i "
         "with r_i = Lambda_ii / Lambda_UR5e,ii,\nand the damping ratio 1/sqrt(2), "
         "D_i = 2 (1/sqrt(2)) sqrt(K_i Lambda_ii), Lambda = (J M^-1 J^T)^-1\nof the nominal "
         "model at initial_q in the mount frame (armature included; the UR5e's at its\n"
         "start, with its plant's armature 0.1): Lambda_ii " +
         figures(g.lambda) + ",\nLambda_UR5e,ii " + figures(g.lambda_ref) + " (kg; kg m^2).";
}

// What the rated limits did to the task, for scenario.yaml's header.
std::string LimitsComment(const TaskLimits& l) {
  return "\nRated limits (docs/robot_import.md#rated-limits): the reference needs at most joint " +
         std::to_string(l.speed.joint) + " at " + FormatMilli(l.speed.value) + " of its " +
         FormatMilli(l.speed.limit) + " rad/s\nand joint " + std::to_string(l.torque.joint) + " " +
         FormatMilli(l.torque.value) + " of its " + FormatMilli(l.torque.limit) + " N m" +
         (l.speed_scale < 1.0 || l.force_scale < 1.0
              ? ",\nwith the task slowed to " + FormatMilli(l.speed_scale) +
                    " of the UR5e's speed (wipe, base, approach, release) and its force " +
                    FormatMilli(l.force_scale) + " of the UR5e's."
              : ": the UR5e's task as it is.");
}

// Where the arm was mounted when the world's mount could not do the task, for scenario.yaml.
std::string MountComment(const ImportSummary& s) {
  if (s.why_moved.empty()) return "";
  return "The arm is mounted at " + MountText(s.mount) + " m in the base frame (scene.xml), " +
         "the deck's mount " + std::to_string(s.mount_searched) + " of " +
         std::to_string(s.mount_tried) + " searched: " + s.why_moved +
         " (docs/robot_import.md#the-mount).\n";
}

// The paper's high-dynamic scenario (`task`) on the imported arm: its robot section the
// import's, with the start configuration and the wall of `layout`, the hold gains for the
// null-space term of arms with more than six joints, the URDF's joint speed limits.
void WriteWipe(const ArmTree& arm, const std::string& task, const TaskLayout& layout,
               const Scenario& scaled, const ImportSummary& summary,
               double damping, double friction,
               const std::string& path) {
  YAML::Node root = YAML::LoadFile(task);
  const auto list = [](const std::vector<double>& xs) {
    YAML::Node node(YAML::NodeType::Sequence);
    for (double x : xs) node.push_back(FormatDouble(x));
    node.SetStyle(YAML::EmitterStyle::Flow);
    return node;
  };
  const int n = static_cast<int>(layout.initial_q.size());
  root["name"] = SafeName(arm.model->getName()) + "_high_dynamic";
  root["description"] =
      "the paper's high-dynamic wiping task on the imported arm " + arm.model->getName();
  YAML::Node robot;
  robot["scene"] = "scene.xml";
  robot["nominal_urdf"] = "robot.urdf";
  robot["nominal_root_link"] = arm.root;
  robot["initial_q"] = list(layout.initial_q);
  robot["torque_limits"] = list(EffortLimits(arm));
  robot["joint_damping"] = FormatDouble(damping);
  robot["joint_friction"] = FormatDouble(friction);
  root["robot"] = robot;
  if (summary.armature > 0.0) {
    root["nominal"]["armature"] = list(std::vector<double>(n, summary.armature));
  }
  root["joint_pd"]["kp"] = list(summary.kp);
  root["joint_pd"]["kd"] = list(summary.kd);
  const TaskGains& g = summary.task_gains;
  root["task_control"]["K_d"] = list({g.K_d.begin(), g.K_d.end()});
  root["task_control"]["D_d"] = list({g.D_d.begin(), g.D_d.end()});
  root["task_control"]["ude_filter_input"] = "velocity";
  root["metrics"]["joint_speed_limits"] = list(SpeedLimits(arm));
  root["wall"]["face_y"] = FormatDouble(layout.face_y);
  if (summary.limits.speed_scale < 1.0 || summary.limits.force_scale < 1.0) {
    root["duration"] = FormatDouble(scaled.duration);
    root["task"]["approach_start"] = FormatDouble(scaled.task.approach_start);
    root["task"]["release_end"] = FormatDouble(scaled.task.release_end);
    root["task"]["wipe_period"] = FormatDouble(scaled.task.wipe_period);
    root["task"]["force_levels"] = list(scaled.task.force_levels);
    root["base"]["motion"]["forward_speed"] = FormatDouble(scaled.base.motion.forward_speed);
    root["base"]["motion"]["lateral_amplitude"] =
        FormatDouble(scaled.base.motion.lateral_amplitude);
    root["base"]["motion"]["yaw_amplitude"] = FormatDouble(scaled.base.motion.yaw_amplitude);
  }
  YAML::Emitter y;
  y << YAML::Comment("The robot " + arm.model->getName() +
                     " imported by mmbench import-urdf from " + arm.source +
                     ":\nthe paper's high-dynamic scenario (mmbench's " +
                     "scenarios/paper/high_dynamic.yaml: base motion, wall,\nsensors, timeline, "
                     "gains) on it, with its robot section, initial_q solved so that the tool\n"
                     "starts where the UR5e's does, joint_pd's gains (the null-space term of an "
                     "arm of more\nthan six joints) and the URDF's joint speed limits "
                     "(docs/robot_import.md#the-task).\n"
                     "task_control.ude_filter_input velocity: the UDE filters the velocities, "
                     "not the paper's\nproducts M0 x_dot, which pass dM0/dt times the base's "
                     "velocity (with them the Jaco2's and the\nUR3's C1 drive joints past their rated "
                     "speeds; docs/controllers.md#control-law).\n" +
                     MountComment(summary) + TaskGainsComment(g) + LimitsComment(summary.limits))
    << root;
  WriteFileAtomic(path, std::string(y.c_str()) + "\n");
}

// The geoms of the folded links moved onto the bodies that carry them (a hand's collisions meet
// the wall as every link's do).
ArmGeometry PlaceGeoms(const ArmTree& arm, ArmGeometry by_link) {
  ArmGeometry by_body;
  for (auto& [link, geoms] : by_link) {
    const auto folded = arm.folded.find(link);
    if (folded == arm.folded.end()) {
      LinkGeoms& body = by_body[link];
      body.visual.insert(body.visual.end(), geoms.visual.begin(), geoms.visual.end());
      body.collision.insert(body.collision.end(), geoms.collision.begin(), geoms.collision.end());
      continue;
    }
    const FoldedLink& f = folded->second;
    LinkGeoms& body = by_body[f.onto];
    for (auto* list : {&geoms.visual, &geoms.collision}) {
      for (ImportedGeom& g : *list) {
        g.origin = ToUrdf(f.pose * FromUrdf(g.origin));
        (list == &geoms.visual ? body.visual : body.collision).push_back(g);
      }
    }
  }
  return by_body;
}

}  // namespace

ImportSummary ImportUrdf(const ImportOptions& o) {
  ArmTree arm = ReadArmTree(o.urdf, o.tool_link);
  const int n = static_cast<int>(arm.moving_joints.size());
  if (!o.initial_q.empty() && static_cast<int>(o.initial_q.size()) != n) {
    throw InputError({"<command line>", 0, 0}, "--initial-q",
                     "needs " + std::to_string(n) + " values (one per moving joint), got " +
                         std::to_string(o.initial_q.size()));
  }
  std::set<std::string> left_out = arm.dropped_links;  // a tool_center and what hangs on it
  for (const std::string& l : arm.lumped) left_out.erase(l);
  const std::vector<PendingGeom> pending =
      CollectGeoms(*arm.model, arm.source, o.packages, left_out, true);
  tinyxml2::XMLDocument world;
  LoadXml(world, o.world);
  const ToolSpec tool = ReadTool(world, o.world);

  OutputDir out(o.out, {"import-urdf", o.force});
  const fs::path staging = fs::path(out.File("scene.xml")).parent_path();
  fs::create_directories(staging / "meshes");
  ImportSummary summary;
  summary.robot = arm.model->getName();
  summary.moving_joints = n;
  summary.tool = arm.tool;
  summary.lumped = arm.lumped;
  summary.armature = o.armature;
  for (const std::string& l : arm.lumped) {
    summary.lumped_mass += LinkInertia(*arm.model->getLink(l)).mass;
  }
  for (const urdf::JointConstSharedPtr& j : arm.moving_joints) {
    if (!j->limits || !(j->limits->effort > 0.0)) summary.no_effort.push_back(j->name);
    if (!j->limits || !(j->limits->velocity > 0.0)) summary.no_velocity.push_back(j->name);
  }
  for (const auto& [name, link] : arm.model->links_) {
    double raised = 0.0;
    LinkInertia(*link, &raised);
    if (raised > 0.0 && arm.Kept(*link)) summary.raised_inertias.push_back({name, raised});
  }
  const ArmGeometry geometry = PlaceGeoms(
      arm,
      ConvertGeoms(pending, (staging / "meshes").string(), summary.mesh_files, o.simplify_visuals));
  // the world with this arm at `mount`, loaded by MuJoCo
  std::optional<Mount> mount = o.base_mount;
  const auto write_scene = [&] {
    tinyxml2::XMLDocument scene;
    LoadXml(scene, o.world);
    RebaseAssetFiles(scene, o.world);  // the world's own files, wherever DIR is
    ReplaceArm(scene, o.world, arm, geometry, mount, o.armature);
    SetHeaderComment(scene, "\n  Written by mmbench import-urdf from " + o.urdf +
                                ": the world of " + o.world +
                                "\n  (see its comments) with its arm replaced by " + summary.robot +
                                ". Links are bodies, the URDF's\n  visuals geoms of "
                                "class arm_visual, its collisions geoms of class arm_collision.\n");
    SaveXml(scene, out.File("scene.xml"));
    char error[1024] = "";
    mjModel* m = mj_loadXML(out.File("scene.xml").c_str(), nullptr, error, sizeof(error));
    if (!m) {
      throw InputError({o.urdf, 0, 0}, "",
                       std::string("the imported arm does not load in MuJoCo: ") + error);
    }
    return std::unique_ptr<mjModel, decltype(&mj_deleteModel)>(m, mj_deleteModel);
  };
  {
    const auto m = write_scene();
    // a hand holds mmbench's tool beyond its collision geometry: the tool meets the wall first
    if (!arm.fingers.empty()) {
      arm.tool_offset = ReachAlongZ(
          m.get(), mj_name2id(m.get(), mjOBJ_BODY, arm.BodyName(arm.tool).c_str()), arm.tool_side);
      if (arm.tool_offset > 0.0) write_scene();
    }
  }
  summary.tool_offset = arm.tool_offset;
  summary.tool_axis_angle = arm.tool_axis_angle;
  summary.fingers = arm.fingers;
  summary.hand_found = arm.hand_found;
  WriteNominalUrdf(arm, tool, out.File("robot.urdf"));
  double damping = 0.0, friction = 0.0;
  summary.dynamics = JointDynamics(arm, damping, friction);
  summary.scenario = n >= SceneIndex::kMinArmDof && !o.task.empty();
  if (summary.scenario) {
    const Scenario task = LoadScenario(o.task);
    if (summary.dynamics.empty()) {
      const std::vector<double> limits = EffortLimits(arm);
      const double weakest = *std::min_element(limits.begin(), limits.end());
      summary.dynamics =
          "none in the URDF: robot.joint_damping 0 N m s/rad and robot.joint_friction 0 N m, "
          "URDF's defaults (the UR5e's " +
          FormatDouble(task.robot.joint_friction) + " N m would be " +
          FormatDouble(std::round(task.robot.joint_friction / weakest * 100) / 100) +
          " of the weakest joint's rated " + FormatDouble(weakest) + " N m)";
    }
    Scenario mine = task;
    mine.robot.scene = out.File("scene.xml");
    mine.robot.nominal_urdf = out.File("robot.urdf");
    mine.robot.nominal_root_link = arm.root;
    mine.robot.torque_limits = EffortLimits(arm);
    mine.robot.joint_damping = damping;
    mine.robot.joint_friction = friction;
    mine.nominal.armature.assign(n, o.armature);
    TaskLayout layout;
    if (o.initial_q.empty()) {
      const Mount world_mount = WorldMount(world, o.world);
      const MountedLayout placed =
          MountArm(o.base_mount.value_or(world_mount), !o.base_mount, task, arm.source,
                   [&](const Mount& m, LayoutFailure& failure) {
                     mount = m;
                     write_scene();
                     return PlaceTask(arm, task, mine, failure);
                   });
      layout = placed.layout;
      summary.mount = placed.mount;
      summary.mount_searched = placed.searched;
      summary.mount_tried = placed.tried;
      summary.riser = std::max(0.0, placed.mount[2] - world_mount[2]);
      summary.why_moved = placed.why_moved;
    } else {
      layout.initial_q = o.initial_q;
      layout.face_y = task.wall.face_y;
    }
    summary.layout = layout;
    summary.start_given = !o.initial_q.empty();
    // the task within the arm's rated limits, scaled where it is not
    mine.robot.initial_q = layout.initial_q;
    mine.wall.face_y = layout.face_y;
    summary.limits = FitTaskToLimits(mine, SpeedLimits(arm), EffortLimits(arm), arm.source);
    HoldGains(out.File("robot.urdf"), arm.root, layout.initial_q, o.armature, summary.kp,
              summary.kd);
    // the UR5e's task inertia as its plant has it (Menagerie's armature), the arm's with its own
    const TaskControlConfig& paper = TaskControlOf(task.controller_sections);
    summary.task_gains =
        FitTaskGains(paper.K_d,
                     TaskInertia(task.robot.nominal_urdf, task.robot.nominal_root_link,
                                 task.robot.initial_q, kDefaultArmature),
                     TaskInertia(out.File("robot.urdf"), arm.root, layout.initial_q, o.armature));
    WriteWipe(arm, o.task, layout, mine, summary, damping, friction, out.File("scenario.yaml"));
    WriteHold(arm, layout.initial_q, summary, damping, friction, out.File("hold.yaml"));
    for (const char* file : {"scenario.yaml", "hold.yaml"}) {
      const Scene check(LoadScenario(out.File(file)));  // what mmbench run will load
    }
  }
  out.Commit();
  return summary;
}

}  // namespace mmbench
