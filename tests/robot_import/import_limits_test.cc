// The wiping task within the imported arm's rated limits (robot_import/task_limits.h): the UR5e's
// own URDF takes the UR5e's task as it is; with its first three joints rated 0.5 rad/s (its task
// needs 0.54 rad/s of joint 3 in the back-off, over 0.8 of that) the task is slowed to fit and
// the scaled timeline written; with its wrist rated 2 N m (gravity and friction alone need 2.7)
// it is refused with the figures, exit 2, nothing written.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;

// the UR5e's URDF with one rating replaced, written into DIR
fs::path Ur5eRated(const testing::TempDir& dir, const std::string& from, const std::string& to) {
  std::string urdf = ReadFile(fs::path(MMBENCH_SOURCE_DIR) / "models/ur5e_nominal.urdf");
  for (size_t at; (at = urdf.find(from)) != std::string::npos;) urdf.replace(at, from.size(), to);
  const fs::path path = dir.path() / "rated.urdf";
  std::ofstream(path) << urdf;
  return path;
}

TEST(ImportLimits, TheUr5eTakesItsOwnTaskAsItIs) {
  const testing::TempDir dir("import_limits_ur5e");
  const fs::path out = dir.path() / "out";
  const testing::Outcome r = testing::RunMmbench("import-urdf " + std::string(MMBENCH_SOURCE_DIR) +
                                                 "/models/ur5e_nominal.urdf --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("the UR5e's task as it is"), std::string::npos) << r.output;
  const YAML::Node s = YAML::LoadFile((out / "scenario.yaml").string());
  EXPECT_EQ(s["task"]["wipe_period"].as<double>(), 16.0);
  EXPECT_EQ(s["duration"].as<double>(), 65.0);
}

TEST(ImportLimits, SlowJointsSlowTheTask) {
  const testing::TempDir dir("import_limits_slow");
  const fs::path out = dir.path() / "out";
  const testing::Outcome r = testing::RunMmbench(
      "import-urdf " + Ur5eRated(dir, "velocity=\"3.14\"", "velocity=\"0.5\"").string() +
      " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("the task scaled to fit"), std::string::npos) << r.output;
  const YAML::Node s = YAML::LoadFile((out / "scenario.yaml").string());
  const double speed = 16.0 / s["task"]["wipe_period"].as<double>();
  EXPECT_LT(speed, 1.0);
  EXPECT_GE(speed, 0.25);
  EXPECT_NEAR(s["base"]["motion"]["forward_speed"].as<double>(), 0.2 * speed, 1e-9);
  EXPECT_NEAR(s["base"]["motion"]["lateral_amplitude"].as<double>(), 0.064 * speed, 1e-9);
  EXPECT_NEAR(s["base"]["motion"]["yaw_amplitude"].as<double>(), 0.05 * speed, 1e-9);
  EXPECT_NEAR(s["task"]["approach_start"].as<double>(), 20.0 - 5.0 / speed, 1e-9);
  EXPECT_NEAR(s["task"]["release_end"].as<double>(), 50.0 + 5.0 / speed, 1e-9);
  EXPECT_NEAR(s["duration"].as<double>(), 65.0 + 2.0 * (5.0 / speed - 5.0), 1e-9);
  EXPECT_EQ(s["task"]["force_levels"][1].as<double>(), 10.0);  // the torques fit as they are
}

TEST(ImportLimits, AWeakWristIsRefusedWithTheFigures) {
  const testing::TempDir dir("import_limits_weak");
  const fs::path out = dir.path() / "out";
  const testing::Outcome r = testing::RunMmbench(
      "import-urdf " + Ur5eRated(dir, "effort=\"28\"", "effort=\"0.5\"").string() + " --out " +
      out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("rated.urdf: the arm cannot do the wiping task within its rated limits"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("joint 4 needing 0.659"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace mmbench
