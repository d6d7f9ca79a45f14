// mmbench import-urdf ROBOT.urdf --out DIR [--tool-link NAME] [--base-mount x,y,z]
//   [--package-path NAME=DIR ...] [--initial-q q1,...]: a robot of its own for mmbench run;
// with --visuals-onto SCENE.xml: the URDF's visuals onto that scene's robot.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/option_checks.h"
#include "config/problems.h"
#include "config/safe_name.h"
#include "config/yaml_writer.h"
#include "robot_import/import.h"
#include "robot_import/visuals_onto.h"
#include "scenario/scenario.h"

namespace mmbench {

// the farthest --base-mount from the base's origin along each axis (m): beyond, the arm would
// hang off its base or stand in the wall
constexpr double kMaxBaseMount = 2.0;

void SetupImportUrdfCommand(CLI::App& app) {
  struct Args {
    ImportOptions options;
    std::vector<std::string> package_paths;
    std::vector<double> base_mount;
    std::string visuals_onto;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("import-urdf",
                         "turn a URDF (meshes in any format assimp reads) into a scene, a nominal "
                         "model and a scenario for mmbench run, or dress a scene's robot in its "
                         "visual meshes (docs/robot_import.md)");
  cmd->add_option("urdf", a->options.urdf, "the robot's URDF (xacro already expanded)")
      ->required()
      ->transform(DataFile());
  cmd->add_option("--out", a->options.out, "output directory (created when complete)")->required();
  cmd->add_flag("--force", a->options.force, kForceHelp);
  CLI::Option* tool = cmd->add_option(
      "--tool-link", a->options.tool_link,
      "link that carries mmbench's tool (default: the child of the last moving joint)");
  CLI::Option* mount = cmd->add_option("--base-mount", a->base_mount,
                                       "position of the arm's root on the base, in the base frame "
                                       "(m; default: where the UR5e sits)")
                           ->delimiter(',')
                           ->expected(3)
                           ->check(NumberIn(-kMaxBaseMount, kMaxBaseMount));
  cmd->add_option("--package-path", a->package_paths,
                  "where a ROS package of package:// mesh paths is, NAME=DIR (repeatable)");
  CLI::Option* initial_q =
      cmd->add_option("--initial-q", a->options.initial_q,
                      "the scenario's start configuration, one value per moving joint (default: "
                      "solved by inverse kinematics, the tool where the UR5e's starts)")
          ->delimiter(',')
          ->check(NumberIn(-kInitialQLimit, kInitialQLimit));
  CLI::Option* armature =
      cmd->add_option("--armature", a->options.armature,
                      "rotor inertia added to every moving joint of the plant and of the "
                      "scenario's nominal model (kg m^2; kg for a prismatic joint; default 0.1)")
          ->check(NumberIn(0.0, kMaxArmature));
  cmd->add_option("--simplify-visuals", a->options.simplify_visuals,
                  "the fraction of its triangles each visual mesh keeps, for faster pictures "
                  "(meshoptimizer; collision meshes are never simplified; default 1: all)")
      ->check(CLI::Range(1e-3, 1.0));
  cmd->add_option("--visuals-onto", a->visuals_onto,
                  "instead: put the URDF's visuals onto the bodies of this MJCF scene's robot "
                  "(the same robot: the kinematics are checked) and write DIR/scene.xml only")
      ->transform(DataFile())
      ->excludes(tool)
      ->excludes(mount)
      ->excludes(initial_q)
      ->excludes(armature);
  cmd->callback([a, cmd] {
    // the hints name mmbench as it was started: build/mmbench in a clone, mmbench installed
    const std::string mmbench = cmd->get_parent()->get_name();
    for (const std::string& p : a->package_paths) {
      const size_t eq = p.find('=');
      if (eq == std::string::npos || eq == 0) {
        throw InputError({"<command line>", 0, 0}, "--package-path",
                         "expected NAME=DIR, got '" + p + "'");
      }
      a->options.packages[p.substr(0, eq)] = p.substr(eq + 1);
    }
    if (!a->visuals_onto.empty()) {
      const VisualsSummary s =
          ImportVisualsOnto({a->options.urdf, a->visuals_onto, a->options.out, a->options.packages,
                             a->options.force, a->options.simplify_visuals});
      std::cout << "mmbench import-urdf: " << s.geoms << " visual geoms of " << s.robot << " ("
                << s.mesh_files << " mesh files) onto " << a->visuals_onto << "; wrote "
                << a->options.out << "/scene.xml (no robot.urdf or scenario.yaml: the scene's "
                << "robot is unchanged)\nuse it:  " << mmbench
                << " render SCENARIO --set robot.scene="
                << std::filesystem::absolute(a->options.out).string() << "/scene.xml ...\n";
      return;
    }
    if (!a->base_mount.empty()) {
      a->options.base_mount = {a->base_mount[0], a->base_mount[1], a->base_mount[2]};
    }
    const ImportSummary s = ImportUrdf(a->options);
    const std::string out = a->options.out;
    std::cout << "mmbench import-urdf: " << s.robot << ", " << s.moving_joints << " moving joints, "
              << s.mesh_files << " mesh files; wrote " << out << '\n';
    if (!s.fingers.empty()) {
      std::cout << "hand: " << s.fingers.size() << " finger joints (";
      for (size_t i = 0; i < s.fingers.size(); ++i) std::cout << (i ? ", " : "") << s.fingers[i];
      std::cout << ") lumped at their default positions"
                << (s.hand_found ? ", its link " + s.tool +
                                       " the tool link (found: --tool-link to "
                                       "choose another)"
                                 : "")
                << "; its collision geometry meets the wall, mmbench's tool held "
                << FormatDouble(std::round(s.tool_offset * 1e4) / 1e4)
                << " m along the tool link's z, past it\n";
    }
    if (s.tool_axis_angle > kToolAxisTolerance) {
      std::cout << "warning: the tool link " << s.tool << " has its z "
                << FormatMilli(s.tool_axis_angle) << " rad from the axis of the last moving joint, "
                << "which a flange turns about: mmbench's tool points along that z, off that "
                << "axis (--tool-link names another link: the flange frame, " << kFlangeFrame
                << " in ROS-Industrial's descriptions)\n";
    }
    if (!s.lumped.empty()) {
      std::cout << "lumped onto the tool link " << s.tool << " (mass and inertia at the default "
                << "joint positions, visuals): ";
      for (size_t i = 0; i < s.lumped.size(); ++i) std::cout << (i ? ", " : "") << s.lumped[i];
      std::cout << " (" << FormatDouble(std::round(s.lumped_mass * 1e6) / 1e6) << " kg)\n";
    }
    const auto joints = [](const std::vector<std::string>& names) {
      std::string text;
      for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
      return text;
    };
    if (!s.no_effort.empty()) {
      std::cout << "no effort limit (missing or 0) on joint(s) " << joints(s.no_effort)
                << ": torque limit 1000 N m taken, not the arm's (robot.torque.limits)\n";
    }
    if (!s.no_velocity.empty()) {
      std::cout << "no velocity limit (missing or 0) on joint(s) " << joints(s.no_velocity) << ": "
                << FormatDouble(MetricsConfig().joint_speed_limits.front())
                << " rad/s taken, not the arm's (metrics.joint_speed_limits)\n";
    }
    for (const auto& [link, deficit] : s.raised_inertias) {
      char text[32];
      std::snprintf(text, sizeof(text), "%.3g", deficit);
      std::cout << "inertia of link " << link << " made physical: its principal moments broke "
                << "the triangle inequality by " << text
                << " kg m^2; the smaller two raised by half that each (plant and nominal model)\n";
    }
    std::cout << "armature " << FormatDouble(s.armature) << " kg m^2 on every moving joint"
              << (s.armature == kDefaultArmature ? " (the default; --armature)" : "") << '\n';
    if (!s.dynamics.empty()) std::cout << "joint dynamics: " << s.dynamics << '\n';
    if (s.scenario) {
      const auto list = [](const std::vector<double>& xs) {
        std::string text;
        for (double x : xs) text += (text.empty() ? "" : ", ") + FormatDouble(x);
        return text;
      };
      std::cout << "joint PD hold (wn " << FormatDouble(kHoldNaturalFrequency) << " rad/s, zeta "
                << FormatDouble(kHoldDampingRatio) << "): kp [" << list(s.kp) << "], kd ["
                << list(s.kd) << "]\n";
      const TaskLimits& t = s.limits;
      std::cout << "rated limits: the task's reference (" << t.samples
                << " samples) needs at most joint " << t.speed.joint << " at "
                << FormatMilli(t.speed.value) << " of its " << FormatMilli(t.speed.limit)
                << " rad/s (t " << FormatMilli(t.speed.time) << " s) and joint " << t.torque.joint
                << " " << FormatMilli(t.torque.value) << " of its " << FormatMilli(t.torque.limit)
                << " N m (t " << FormatMilli(t.torque.time) << " s), within "
                << FormatMilli(kLimitMargin)
                << " of each, and passes " << FormatMilli(t.min_singular)
                << " m/rad from a singularity (t "
                << FormatMilli(t.singular_time) << " s)"
                << (t.speed_scale < 1.0 || t.force_scale < 1.0
                        ? "; the task scaled to fit: its wipe and the base's motion slowed to " +
                              FormatMilli(t.speed_scale) +
                              " of the UR5e's speed, its desired force " +
                              FormatMilli(t.force_scale) + " of the UR5e's"
                        : "; the UR5e's task as it is")
                << '\n';
      const TaskGains& g = s.task_gains;
      std::cout << "task-space gains (the UR5e's natural frequency per axis at the paper's gains, "
                   "damping ratio 1/sqrt(2)): K_d ["
                << list({g.K_d.begin(), g.K_d.end()}) << "], D_d ["
                << list({g.D_d.begin(), g.D_d.end()}) << "]\n";
    }
    if (s.scenario) {
      const TaskLayout& l = s.layout;
      if (s.start_given) {
        std::cout << "wiping task: the start configuration --initial-q's, the wall at y "
                  << FormatDouble(l.face_y) << " m (unchecked)\n";
      } else {
        std::cout << "wiping task: initial_q by inverse kinematics, the tool where the UR5e "
                     "scenarios start it"
                  << (l.shift > 0.0
                          ? ", the task moved " + FormatMilli(l.shift) +
                                " m towards the arm (wall at y " + FormatDouble(l.face_y) + " m)"
                          : ", the wall at y " + FormatDouble(l.face_y) + " m")
                  << "; " << l.path_points << " poses of its path within reach and the joint "
                  << "limits (distance from a singularity "
                  << FormatMilli(l.min_singular) << "; the links "
                  << (l.clearance >= kClearanceHorizon
                          ? "more than " + FormatDouble(kClearanceHorizon)
                          : "at least " + FormatMilli(l.clearance))
                  << " m from the wall"
                  << (l.clearance < kLayoutClearance
                          ? ", nearer than " + FormatDouble(kLayoutClearance) +
                                " m: they may strike it"
                          : "")
                  << ")\n";
        if (!s.why_moved.empty()) {
          std::cout << "mount: moved to " << MountText(s.mount) << " m in the base frame ("
                    << "the deck's mount " << s.mount_searched << " of " << s.mount_tried
                    << " tried"
                    << (s.riser > 0.0 ? ", on a riser of " + FormatMilli(s.riser) + " m" : "")
                    << "): " << s.why_moved << '\n';
        }
      }
      std::cout << "run it:  " << mmbench << " run " << out << "/scenario.yaml --out out/"
                << SafeName(s.robot) << "   [--controller C4 ...]: the paper's high-dynamic "
                << "wipe\nhold it: " << mmbench << " run " << out << "/hold.yaml --out out/"
                << SafeName(s.robot) << "_hold   : a joint PD hold of its start, base still\n";
    } else {
      std::cout << "no scenario written: mmbench run drives arms of 6 joints or more\n";
    }
  });
}

}  // namespace mmbench
