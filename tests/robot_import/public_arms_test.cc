// Public arm descriptions (tests/robot_import/public/, each with its licence and source in
// docs/robot_import.md#public-arms), imported by `mmbench import-urdf FILE --out DIR
// [--package-path ...]` alone: the printed run wipes the wall under C1 and C4 over the paper's
// full 65 s high-dynamic timeline, status ok, the force RMSE under 3 N.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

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
                                               " --package-path xarm_gripper=@xarm6"}),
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

}  // namespace
}  // namespace mmbench
