// Public arm descriptions (tests/robot_import/public/, each with its licence and source in
// docs/robot_import.md#public-arms), imported by `mmbench import-urdf FILE --out DIR
// [--package-path ...]` alone: for the panda, the UR10, the xArm6, the Gen3 and the Jaco2 the
// printed run wipes the wall under C1 and C4 over the paper's full 65 s high-dynamic timeline,
// status ok, the force RMSE under 3 N (the UR3's ends degraded: docs/robot_import.md#arms-tried);
// beside it what the import found: the flange frame, a hand on its link's -z, a mount on a riser.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/load.h"
#include "scene/scene.h"
#include "sim/plant_io.h"
#include "support/cli.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;

struct Arm {
  const char* name;
  const char* urdf;      // under tests/robot_import/public/
  const char* packages;  // " --package-path NAME=DIR" with DIR under it; "" for none
};

class PublicArmTest : public ::testing::TestWithParam<Arm> {};

TEST_P(PublicArmTest, ImportsAloneAndWipesUnderC1AndC4) {
  const Arm& arm = GetParam();
  const std::string public_dir = std::string(MMBENCH_SOURCE_DIR) + "/tests/robot_import/public/";
  const testing::TempDir dir(std::string("public_") + arm.name);
  std::string packages = arm.packages;
  for (size_t at; (at = packages.find("=@")) != std::string::npos;) {
    packages.replace(at, 2, "=" + public_dir);
  }
  const fs::path out = dir.path() / "imported";
  const testing::Outcome r = testing::RunMmbench("import-urdf " + public_dir + arm.urdf +
                                                 " --out " + out.string() + packages);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* controller : {"C1", "C4"}) {
    const fs::path run = dir.path() / controller;
    const testing::Outcome w =
        testing::RunMmbench("run " + (out / "scenario.yaml").string() + " --out " + run.string() +
                            " --controller " + controller);
    ASSERT_EQ(w.code, 0) << w.output;
    const nlohmann::json m = nlohmann::json::parse(ReadFile(run / "metrics.json"));
    EXPECT_EQ(m["status"]["state"], "ok") << controller << m.dump(2);
    EXPECT_LT(m["force"]["rmse"].get<double>(), 3.0) << controller << m.dump(2);
    std::cout << arm.name << " " << controller << ": force RMSE " << m["force"]["rmse"]
              << " N, MAE " << m["force"]["mae"] << " N\n";
  }
}

INSTANTIATE_TEST_SUITE_P(Arms, PublicArmTest,
                         ::testing::Values(Arm{"FrankaPandaHand", "franka_panda/panda_hand.urdf",
                                               " --package-path franka_description=@franka_panda"},
                                           Arm{"Ur10", "ur10/ur10_robot.urdf",
                                               " --package-path ur_description=@ur10"},
                                           Arm{"XArm6Gripper", "xarm6/xarm6_with_gripper.urdf",
                                               " --package-path xarm_description=@xarm6"
                                               " --package-path xarm_gripper=@xarm6"},
                                           Arm{"KinovaGen3", "kinova_gen3/gen3_7dof.urdf",
                                               " --package-path "
                                               "kortex_description=@kinova_gen3"},
                                           Arm{"KinovaJaco2Hand", "kinova_jaco2/j2n6s300.urdf",
                                               " --package-path "
                                               "kinova_description=@kinova_jaco2"}),
                         [](const auto& info) { return std::string(info.param.name); });

// xArm6 with its gripper (six revolute finger joints, five of them mimics, 0.85 rad of travel):
// found as a hand without --tool-link; its task-space gains fitted to it (with the UR5e's, C1
// diverged at 44 s, the 0.11 kg wrist at 13 rad/s): its task inertia at the start is not the
// UR5e's, so neither are its gains
TEST(PublicArmHand, XArm6GripperIsFoundAsAHandAndGetsItsOwnGains) {
  const std::string public_dir = std::string(MMBENCH_SOURCE_DIR) + "/tests/robot_import/public/";
  const testing::TempDir dir("public_xarm6");
  const fs::path out = dir.path() / "imported";
  const testing::Outcome r =
      testing::RunMmbench("import-urdf " + public_dir + "xarm6/xarm6_with_gripper.urdf --out " +
                          out.string() + " --package-path xarm_description=" + public_dir +
                          "xarm6 --package-path xarm_gripper=" + public_dir + "xarm6");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("hand: 6 finger joints"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("its link xarm_gripper_base_link the tool link"), std::string::npos)
      << r.output;
  const std::string scenario = ReadFile(out / "scenario.yaml");
  EXPECT_EQ(scenario.find("K_d: [200, 200, 200, 20, 20, 20]"), std::string::npos) << scenario;
  EXPECT_NE(scenario.find("task_control.K_d and D_d fitted to the arm"), std::string::npos);
}

// The tool's pose at the start of `s` in the plant, the position of body `body` and the axis of
// the arm's last joint then.
struct StartPose {
  Eigen::Isometry3d X_IT;
  Eigen::Vector3d body, last_axis;
};
StartPose AtStart(const Scenario& s, const char* body) {
  const Scene scene(s);
  mjData* d = mj_makeData(scene.model());
  for (int i = 0; i < scene.index().arm_joints(); ++i) {
    d->qpos[scene.index().arm_qpos[i]] = s.robot.initial_q[i];
  }
  mj_forward(scene.model(), d);
  const int b = mj_name2id(scene.model(), mjOBJ_BODY, body);
  EXPECT_GE(b, 0) << body;
  const int last = scene.model()->dof_jntid[scene.index().arm_dof.back()];
  const StartPose p{SitePose(d, scene.index().site_tool),
                    b >= 0 ? Eigen::Vector3d(d->xpos + 3 * b) : Eigen::Vector3d::Zero(),
                    Eigen::Vector3d(d->xaxis + 3 * last)};
  mj_deleteData(d);
  return p;
}

// Imports tests/robot_import/public/`urdf` with `packages` into dir/imported; returns the output.
std::string ImportPublic(const testing::TempDir& dir, const std::string& urdf,
                         const std::string& packages, const std::string& options = "",
                         const std::string& folder = "imported") {
  const std::string public_dir = std::string(MMBENCH_SOURCE_DIR) + "/tests/robot_import/public/";
  const testing::Outcome r = testing::RunMmbench(
      "import-urdf " + public_dir + urdf + " --out " + (dir.path() / folder).string() +
      " --package-path " + packages + "=" + public_dir + fs::path(urdf).parent_path().string() +
      options);
  EXPECT_EQ(r.code, 0) << r.output;
  return r.output;
}

const Scenario& Paper() {
  static const Scenario s =
      LoadScenario(std::string(MMBENCH_SOURCE_DIR) + "/scenarios/paper/high_dynamic.yaml");
  return s;
}

// Kinova's Gen3: its last joint's link bracelet_link has its z pointing back into the arm; the
// tool link is its flange frame end_effector_link, found along the fixed joint below it, so the
// tool points away from the arm, at the wall, past the bracelet
TEST(PublicArmTool, KinovaGen3TakesItsFlangeFrameAndPointsTheToolAwayFromTheArm) {
  const testing::TempDir dir("public_gen3");
  const std::string output = ImportPublic(dir, "kinova_gen3/gen3_7dof.urdf", "kortex_description");
  const std::string nominal = ReadFile(dir.path() / "imported/robot.urdf");
  EXPECT_NE(nominal.find("<parent link=\"end_effector_link\"/>"), std::string::npos);
  const StartPose p = AtStart(LoadScenario(dir.path() / "imported/scenario.yaml"), "bracelet_link");
  const Eigen::Isometry3d want = AtStart(Paper(), "wrist_3_link").X_IT;
  EXPECT_LT((p.X_IT.translation() - want.translation()).norm(), 1e-4);  // the wall not moved
  EXPECT_LT(Eigen::AngleAxisd(p.X_IT.linear() * want.linear().transpose()).angle(), 1e-3);
  EXPECT_GT((p.X_IT.translation() - p.body).dot(p.X_IT.linear().col(2)), 0.05);
  EXPECT_EQ(output.find("they may strike it"), std::string::npos) << output;
  // no <dynamics>: URDF's defaults, no friction (the UR5e's 2 N m: 0.22 of its wrists' rating)
  EXPECT_NE(output.find("joint dynamics: none in the URDF: robot.joint_damping 0 N m s/rad and "
                        "robot.joint_friction 0 N m, URDF's defaults (the UR5e's 2 N m would be "
                        "0.22 of the weakest joint's rated 9 N m)"),
            std::string::npos)
      << output;
  const Scenario mine = LoadScenario(dir.path() / "imported/scenario.yaml");
  EXPECT_EQ(mine.robot.joint_friction, 0.0);
  EXPECT_EQ(mine.robot.joint_damping, 0.0);
  // the start chosen keeps its wrist's joints 5 and 7 out of line along the whole reference;
  // the start the layout took before it followed the null-space PD's rest point (C4 diverged
  // from it) brings them in line, which the Jacobian's smallest singular value alone
  // does not show (it crosses joint 6 = 0 twice a sway period)
  const auto distance = [](const std::string& printed) {
    const size_t at = printed.find(" m/rad from a singularity (t ");
    return at == std::string::npos
               ? -1.0
               : std::stod(printed.substr(printed.rfind("passes ", at) + 7, at));
  };
  EXPECT_GE(distance(output), 0.05) << output;
  const std::string before = ImportPublic(
      dir, "kinova_gen3/gen3_7dof.urdf", "kortex_description",
      " --initial-q=[0.063016,0.661252,-1.449225,2.168411,0.315464,-0.58138,-1.170009]", "before");
  EXPECT_GE(distance(before), 0.0) << before;
  EXPECT_LT(distance(before), 0.005) << before;
}

// Kinova's Jaco2 with its three-finger hand, described with the hand link's z pointing back into
// the arm (the fingers on its -z): found as a hand, the tool held past the fingers on that side,
// pointing at the wall; its low rated speeds (0.628 rad/s) slow the task
TEST(PublicArmTool, KinovaJaco2HandOnItsLinksMinusZHoldsTheToolPastTheFingers) {
  const testing::TempDir dir("public_jaco2");
  const std::string output = ImportPublic(dir, "kinova_jaco2/j2n6s300.urdf", "kinova_description");
  EXPECT_NE(output.find("hand: 6 finger joints"), std::string::npos) << output;
  EXPECT_NE(output.find("its link j2n6s300_link_6 the tool link"), std::string::npos) << output;
  EXPECT_NE(output.find("the task scaled to fit"), std::string::npos) << output;
  const Scenario mine = LoadScenario(dir.path() / "imported/scenario.yaml");
  EXPECT_LT(mine.base.motion.forward_speed, Paper().base.motion.forward_speed);
  // the tool ahead of the hand's link along the tool's z, past the fingers (0.163 m), pointing at
  // the wall (+y)
  const StartPose p = AtStart(mine, "j2n6s300_link_6");
  EXPECT_GT((p.X_IT.translation() - p.body).dot(p.X_IT.linear().col(2)), 0.163);
  EXPECT_GT(p.X_IT.linear().col(2).y(), 0.999);
  EXPECT_EQ(output.find("they may strike it"), std::string::npos) << output;
}

// UR's UR3 (0.5 m of reach), its tool on its flange tool0: it reaches the wipe from the deck with
// the task moved 0.45 m towards it (docs/robot_import.md#arms-tried), the tool at the UR5e
// scenarios' start less that shift, each start angle the turn of it nearest the middle of its
// limits (+-2 pi: within +-pi; solved, joint 1 came out at -5.85 rad, and the back-off drove it
// onto its limit)
TEST(PublicArmTask, Ur3StartsItsAnglesInTheMiddleOfTheirLimits) {
  const testing::TempDir dir("public_ur3");
  const std::string output = ImportPublic(dir, "ur3/ur3_robot.urdf", "ur_description");
  EXPECT_NE(output.find("the task moved 0.45 m towards the arm"), std::string::npos) << output;
  const Scenario mine = LoadScenario(dir.path() / "imported/scenario.yaml");
  for (double q : mine.robot.initial_q) EXPECT_LE(std::abs(q), M_PI + 1e-9) << q;
  const StartPose p = AtStart(mine, "tool0");
  const Eigen::Isometry3d want = AtStart(Paper(), "wrist_3_link").X_IT;
  const double shift = Paper().wall.face_y - mine.wall.face_y;
  EXPECT_NEAR(shift, 0.45, 1e-9);
  EXPECT_LT((p.X_IT.translation() - want.translation() + Eigen::Vector3d(0, shift, 0)).norm(),
            1e-4);
}

// On the Jaco2, C1 with the paper's UDE, which filters M0 x_dot and M0 v and so passes dM0/dt
// times the base's velocity, drives a joint past its rated speed (joint 6 at 1.15 rad/s at
// 65.2 s, rated 0.838); filtering the velocities (ude_filter_input velocity, what the import
// writes) it ends ok (docs/controllers.md#control-law). With the paper's damping ratio, the
// UR3's C1 diverged under the base's drive alone.
TEST(PublicArmUde, OnTheJaco2TheProductFormOfTheUdeDrivesAJointPastItsRatedSpeed) {
  const testing::TempDir dir("public_jaco2_ude");
  ImportPublic(dir, "kinova_jaco2/j2n6s300.urdf", "kinova_description");
  std::map<std::string, nlohmann::json> status;
  for (const char* form : {"product", "velocity"}) {
    const fs::path run = dir.path() / form;
    const testing::Outcome r = testing::RunMmbench(
        "run " + (dir.path() / "imported/scenario.yaml").string() + " --out " + run.string() +
        " --controller C1 --set task_control.ude_filter_input=" + form);
    EXPECT_EQ(r.code, form == std::string("product") ? 4 : 0) << r.output;  // 4: degraded
    status[form] = nlohmann::json::parse(ReadFile(run / "metrics.json"))["status"];
  }
  EXPECT_EQ(status["product"]["state"], "degraded");
  EXPECT_NE(status["product"].dump().find("over its rated 0.8378 rad/s"), std::string::npos)
      << status["product"].dump();
  EXPECT_EQ(status["velocity"]["state"], "ok") << status["velocity"].dump();
  // the form the import writes
  EXPECT_NE(ReadFile(dir.path() / "imported/scenario.yaml").find("ude_filter_input: velocity"),
            std::string::npos);
}

// ros-industrial's UR10: the end of its moving chain, wrist_3_link, has its z across the wrist
// (its last joint turns about its y) and two fixed links below it, ee_link and the flange frame
// tool0 (REP 199: z out of the flange). The tool link is tool0: mmbench's tool points along the
// last joint's axis, out of the flange, and the wrist's links keep 6 cm from the wall (on
// wrist_3_link's z they passed 1.4 cm from it)
TEST(PublicArmTool, Ur10TakesItsFlangeFrameTool0AndPointsTheToolAlongItsLastJoint) {
  const testing::TempDir dir("public_ur10_flange");
  const std::string output = ImportPublic(dir, "ur10/ur10_robot.urdf", "ur_description");
  EXPECT_EQ(output.find("warning: the tool link"), std::string::npos) << output;
  EXPECT_NE(output.find("the links at least 0.06 m from the wall"), std::string::npos) << output;
  const StartPose p = AtStart(LoadScenario(dir.path() / "imported/scenario.yaml"), "tool0");
  const Eigen::Vector3d z = p.X_IT.linear().col(2);
  EXPECT_GT(std::abs(p.last_axis.dot(z)), 1.0 - 1e-9);  // wrist_3_joint's
  // the tool's centre on that axis, past the flange
  const Eigen::Vector3d out = p.X_IT.translation() - p.body;
  EXPECT_GT(out.dot(z), 0.0);
  EXPECT_LT((out - out.dot(z) * z).norm(), 1e-9);
}

// the same UR10 without its flange frame: the tool link found is wrist_3_link, whose z is across
// the last joint's axis; the import says so
TEST(PublicArmTool, AToolLinkAcrossTheLastJointsAxisIsReported) {
  const testing::TempDir dir("public_ur10_noflange");
  const std::string public_dir = std::string(MMBENCH_SOURCE_DIR) + "/tests/robot_import/public/";
  std::string urdf = ReadFile(public_dir + "ur10/ur10_robot.urdf");
  for (size_t at; (at = urdf.find("\"tool0\"")) != std::string::npos;) {
    urdf.replace(at, 7, "\"tool0_gone\"");
  }
  const fs::path mine = dir.path() / "ur10_no_flange.urdf";
  testing::WriteFile(mine, urdf);
  const testing::Outcome r = testing::RunMmbench(
      "import-urdf " + mine.string() + " --out " + (dir.path() / "imported").string() +
      " --package-path ur_description=" + public_dir + "ur10 --base-mount 0,0,0.35");
  EXPECT_NE(r.output.find("warning: the tool link wrist_3_link has its z 1.571 rad from the axis "
                          "of the last moving joint"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace mmbench
