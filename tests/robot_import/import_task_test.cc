// The wiping task of an import: descriptions written by the project (a UR5e rooted at ROS's
// "world" with a two-finger hand, mimic finger and scaled meshes; a 7-joint arm with the panda's
// kinematics, with that hand and without) import, their start configuration is solved by
// inverse kinematics to the UR5e scenarios' tool pose, the hold holds it, and the printed run
// command, run as printed, wipes the wall under C1, C4, admittance, parallel_fp and osc_hybrid
// on the paper's high-dynamic timeline with the tool on the wall through the force segments,
// status ok. An arm too short for the task is refused with the reason.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "robot_import/import.h"
#include "robot_import/test_robot.h"
#include "scenario/load.h"
#include "scene/scene.h"
#include "sim/plant_io.h"
#include "support/cli.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;

struct Case {
  const char* name;
  std::string (*urdf)();
  const char* options;
  int joints;
};

std::string Ur5eWorldRootHand() {
  return testing::WithoutToolCenter(
      testing::Ur5eUrdfWithVisuals(std::string(testing::kWorldRoot) + testing::kTwoFingerHand));
}
std::string SevenJointsWorldRootHand() {
  return testing::SevenJointArmUrdf(std::string(testing::kWorldRoot) + testing::kTwoFingerHand);
}
std::string SevenJoints() { return testing::SevenJointArmUrdf(); }

class ImportTaskTest : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const Case& c = GetParam();
    const fs::path urdf = testing::WriteTestRobot(dir_.path(), c.urdf());
    const testing::Outcome r = testing::RunMmbench(
        "import-urdf " + urdf.string() + " --out " + (dir_.path() / "imported").string() +
        " --package-path test_description=" + (dir_.path() / "robot").string() + c.options);
    ASSERT_EQ(r.code, 0) << r.output;
    output_ = r.output;
  }
  // the command the import printed after `label`, up to its bracketed options: it names the
  // mmbench that was started
  std::string Printed(const std::string& label) const {
    const size_t at = output_.find(label);
    EXPECT_NE(at, std::string::npos) << output_;
    const size_t from = output_.find_first_not_of(' ', at + label.size());
    const std::string command = output_.substr(from, output_.find("  ", from) - from);
    EXPECT_EQ(command.rfind(std::string(MMBENCH_BINARY) + " run ", 0), 0) << command;
    return command;
  }
  // runs the command line `args` in the test's folder (the printed commands name out/ relative
  // to it)
  nlohmann::json Run(const std::string& args) const {
    const testing::Outcome r =
        testing::RunShell("cd " + dir_.path().string() + " && " + args + " --force");
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
    const std::string out = args.substr(args.find("--out ") + 6);
    return nlohmann::json::parse(
        ReadFile(dir_.path() / out.substr(0, out.find(' ')) / "metrics.json"));
  }

  testing::TempDir dir_{"import_task"};
  std::string output_;
};

TEST_P(ImportTaskTest, StartsTheToolWhereTheUr5eScenariosDo) {
  const Scenario paper =
      LoadScenario(std::string(MMBENCH_SOURCE_DIR) + "/scenarios/paper/high_dynamic.yaml");
  const Scenario mine = LoadScenario(dir_.path() / "imported/scenario.yaml");
  ASSERT_EQ(static_cast<int>(mine.robot.initial_q.size()), GetParam().joints);
  const auto tool = [](const Scenario& s) {
    const Scene scene(s);
    mjData* d = mj_makeData(scene.model());
    for (int i = 0; i < scene.index().arm_joints(); ++i) {
      d->qpos[scene.index().arm_qpos[i]] = s.robot.initial_q[i];
    }
    mj_forward(scene.model(), d);
    const Eigen::Isometry3d X = SitePose(d, scene.index().site_tool);
    mj_deleteData(d);
    return X;
  };
  // in the plant (MuJoCo), the tool at the UR5e's start pose less the task's shift towards the
  // arm, as far from the wall
  const Eigen::Isometry3d want = tool(paper), got = tool(mine);
  const double shift = paper.wall.face_y - mine.wall.face_y;
  EXPECT_GE(shift, 0.0);
  EXPECT_NEAR((got.translation() - want.translation() + Eigen::Vector3d(0, shift, 0)).norm(), 0.0,
              1e-4);
  EXPECT_LT(Eigen::AngleAxisd(got.linear() * want.linear().transpose()).angle(), 1e-3);
  EXPECT_EQ(mine.duration, paper.duration);  // the paper's high-dynamic timeline
  EXPECT_EQ(mine.base.motion.lateral_amplitude, paper.base.motion.lateral_amplitude);
}

TEST_P(ImportTaskTest, HoldsItsStartStill) {
  const nlohmann::json m = Run(Printed("hold it:") + " --set duration=2");
  EXPECT_EQ(m["status"]["state"], "ok") << m.dump(2);
  EXPECT_LT(m["health"]["speed_ratio"].get<double>(), 1e-4) << m.dump(2);
}

TEST_P(ImportTaskTest, ThePrintedRunWipesTheWallUnderEveryTaskController) {
  for (const char* controller : {"", " --controller C4", " --controller admittance",
                                 " --controller parallel_fp", " --controller osc_hybrid"}) {
    const nlohmann::json m = Run(Printed("run it:") + controller);
    EXPECT_EQ(m["status"]["state"], "ok") << controller << m.dump(2);
    EXPECT_EQ(m["health"]["contact_loss_time"].get<double>(), 0.0) << controller;
    EXPECT_EQ(m["health"]["link_contact_time"].get<double>(), 0.0) << controller;
    // below the smallest force level (5 N): the force is tracked, not merely touched
    EXPECT_LT(m["force"]["rmse"].get<double>(), 5.0) << controller;
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, ImportTaskTest,
                         ::testing::Values(Case{"Ur5eWorldRootHand", Ur5eWorldRootHand, "", 6},
                                           Case{"SevenJointsWorldRootHand",
                                                SevenJointsWorldRootHand, " --tool-link tool0", 7},
                                           Case{"SevenJoints", SevenJoints, "", 7}),
                         [](const auto& info) { return std::string(info.param.name); });

// a mount above the deck stands on a riser: a cylinder of the base from the deck up to it, which
// meets the world as the base's body does; on the deck, none
TEST(ImportMount, AMountAboveTheDeckStandsOnARiser) {
  for (const double z : {0.5, 0.35}) {
    const testing::TempDir dir("import_riser");
    const fs::path urdf = testing::WriteTestRobot(dir.path(), Ur5eWorldRootHand());
    const testing::Outcome r = testing::RunMmbench(
        "import-urdf " + urdf.string() + " --out " + (dir.path() / "imported").string() +
        " --package-path test_description=" + (dir.path() / "robot").string() +
        " --base-mount 0.05,0.02," + std::to_string(z));
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_EQ(r.output.find("mount: moved"), std::string::npos) << r.output;  // given, kept
    const std::unique_ptr<mjModel, testing::ModelDeleter> m(
        mj_loadXML((dir.path() / "imported/scene.xml").c_str(), nullptr, nullptr, 0));
    ASSERT_TRUE(m);
    const int base = mj_name2id(m.get(), mjOBJ_BODY, "mir_base");
    const int arm = mj_name2id(m.get(), mjOBJ_BODY, "arm_base");
    EXPECT_NEAR(m->body_pos[3 * arm + 2], z, 1e-12);
    const int riser = mj_name2id(m.get(), mjOBJ_GEOM, "arm_riser");
    if (z == 0.35) {
      EXPECT_LT(riser, 0);
      continue;
    }
    ASSERT_GE(riser, 0);
    EXPECT_EQ(m->geom_bodyid[riser], base);
    EXPECT_EQ(m->geom_type[riser], mjGEOM_CYLINDER);
    EXPECT_NEAR(m->geom_size[3 * riser], 0.06, 1e-12);
    EXPECT_NEAR(m->geom_size[3 * riser + 1], 0.5 * (z - 0.35), 1e-12);
    EXPECT_NEAR(m->geom_pos[3 * riser], 0.05, 1e-12);
    EXPECT_NEAR(m->geom_pos[3 * riser + 1], 0.02, 1e-12);
    EXPECT_NEAR(m->geom_pos[3 * riser + 2], 0.5 * (z + 0.35), 1e-12);
    const int body = mj_name2id(m.get(), mjOBJ_GEOM, "mir_body");
    EXPECT_EQ(m->geom_contype[riser], m->geom_contype[body]);
    EXPECT_EQ(m->geom_conaffinity[riser], m->geom_conaffinity[body]);
  }
}

TEST(ImportTaskRefusal, AnArmThatCannotReachTheWallIsRefusedWithTheReason) {
  const testing::TempDir dir("import_short_arm");
  std::string urdf = testing::SevenJointArmUrdf();
  for (const char* length : {"-0.316", "0.384"}) {  // the upper arm and forearm cut to 0.1 m
    const std::string from = std::string(length) + " 0\"";
    urdf.replace(urdf.find(from), from.size(),
                 std::string(length[0] == '-' ? "-" : "") + "0.1 0\"");
  }
  const fs::path file = testing::WriteTestRobot(dir.path(), urdf);
  const testing::Outcome r = testing::RunMmbench(
      "import-urdf " + file.string() + " --out " + (dir.path() / "out").string() +
      " --package-path test_description=" + (dir.path() / "robot").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(file.string() + ": the arm cannot do the wiping task"), std::string::npos)
      << r.output;
  // the deck's mounts searched, the best found and what stopped it: arms of 0.1 m cannot reach
  // the start 0.45 m up, nor 0.15 m up from the highest riser
  EXPECT_NE(r.output.find("nor from any of the 11 mounts searched on the base's deck"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("Best found, at the mount (0, "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("of the 10 wiping poses; the next, at the wall at z "), std::string::npos)
      << r.output;
  EXPECT_TRUE(r.output.find("out of reach (the nearest the solver got: ") != std::string::npos ||
              r.output.find("beyond its limits [") != std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

// A task whose sway and yaw have different periods: they do not peak together, so each wall pose
// is checked with the base swayed each way and yawed each way, 3 + 12 poses beside the start and
// half way (the paper's scenarios, in phase: 11, whose refusals count 10 wiping poses)
TEST(ImportTaskPoses, SwayAndYawOfDifferentPeriodsAreCheckedEveryWayRound) {
  const testing::TempDir dir("import_task_periods");
  std::string task = ReadFile(fs::path(MMBENCH_SOURCE_DIR) / "scenarios/paper/high_dynamic.yaml");
  const std::string models = std::string(MMBENCH_SOURCE_DIR) + "/models/";
  for (size_t at; (at = task.find("../../models/")) != std::string::npos;) {
    task.replace(at, 13, models);
  }
  const std::string period = "yaw_period: 8.0";
  ASSERT_NE(task.find(period), std::string::npos);
  task.replace(task.find(period), period.size(), "yaw_period: 5.0");
  std::ofstream(dir.path() / "task.yaml") << task;
  ImportOptions o;
  o.urdf = std::string(MMBENCH_SOURCE_DIR) + "/models/ur5e_nominal.urdf";
  o.tool_link = "tool0";
  o.out = (dir.path() / "out").string();
  o.task = (dir.path() / "task.yaml").string();
  EXPECT_EQ(ImportUrdf(o).layout.path_points, 17);
}

}  // namespace
}  // namespace mmbench
