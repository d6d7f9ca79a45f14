// A URDF's names are someone else's: link names that are paths become safe and unique mesh file
// names inside the output folder, a robot name that is a path a safe scenario name.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "robot_import/test_robot.h"
#include "support/cli.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;

std::string ReplaceAll(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// imports `urdf` from dir/robot into dir/work/out; expects that nothing else appears in dir
testing::Outcome Import(const fs::path& dir, const std::string& urdf) {
  const fs::path file = testing::WriteTestRobot(dir, urdf);
  fs::create_directories(dir / "work");
  const testing::Outcome r =
      testing::RunMmbench("import-urdf " + file.string() + " --out " + (dir / "work/out").string() +
                          " --package-path test_description=" + (dir / "robot").string());
  std::set<std::string> top, work, robot;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) top.insert(e.path().filename());
  for (const fs::directory_entry& e : fs::directory_iterator(dir / "work")) {
    work.insert(e.path().filename());
  }
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir / "robot")) {
    robot.insert(fs::relative(e.path(), dir / "robot").string());
  }
  EXPECT_EQ(top, (std::set<std::string>{"robot", "work"}));
  EXPECT_EQ(work, (std::set<std::string>{"out"}));
  EXPECT_EQ(robot,
            (std::set<std::string>{"arm.urdf", "meshes", "meshes/cube.dae", "meshes/tetra.stl"}));
  return r;
}

TEST(ImportNamesTest, LinkNamesThatArePathsMakeSafeUniqueMeshFilesInTheOutput) {
  const testing::TempDir temp("import_link_names");
  // link1 (the cube: two submeshes) and link2 (the tetrahedron) renamed to traversals that
  // make the same safe name: every character but A-Z a-z 0-9 _ . - and a leading '.' become '_'
  const std::string urdf =
      ReplaceAll(ReplaceAll(testing::TestArmUrdf(), "\"link1\"", "\"../../../outside/pwn\""),
                 "\"link2\"", "\"../../../outside_pwn\"");
  const testing::Outcome r = Import(temp.path(), urdf);
  ASSERT_EQ(r.code, 0) << r.output;

  const fs::path out = temp.path() / "work/out";
  std::vector<std::string> meshes;
  for (const fs::directory_entry& e : fs::directory_iterator(out / "meshes")) {
    meshes.push_back(e.path().filename());
  }
  std::sort(meshes.begin(), meshes.end());
  // links in name order: ".../outside/pwn" first ('/' < '_'), the second gets "-2"
  EXPECT_EQ(meshes, (std::vector<std::string>{"_._.._.._outside_pwn-2_visual0_0.stl",
                                              "_._.._.._outside_pwn_visual0_0.stl",
                                              "_._.._.._outside_pwn_visual0_1.stl"}));
  const std::string scene = ReadFile(out / "scene.xml");
  for (const std::string& m : meshes) {
    EXPECT_NE(scene.find("file=\"meshes/" + m + "\""), std::string::npos) << m;
  }
}

TEST(ImportNamesTest, RobotNameThatIsAPathMakesASafeScenarioName) {
  const testing::TempDir temp("import_robot_name");
  const std::string urdf =
      ReplaceAll(testing::Ur5eUrdfWithVisuals(), "<robot name=\"ur5e_nominal\"",
                 "<robot name=\"../../escape/evil arm\"");
  const testing::Outcome r = Import(temp.path(), urdf);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const auto& [file, name] :
       {std::pair{"hold.yaml", "_._.._escape_evil_arm"},
        std::pair{"scenario.yaml", "_._.._escape_evil_arm_high_dynamic"}}) {
    const fs::path scenario = temp.path() / "work/out" / file;
    EXPECT_NE(ReadFile(scenario).find("name: " + std::string(name) + "\n"), std::string::npos)
        << ReadFile(scenario);
    const testing::Outcome check = testing::RunMmbench("validate " + scenario.string());
    EXPECT_EQ(check.code, 0) << check.output;
  }
  EXPECT_NE(r.output.find("--out out/_._.._escape_evil_arm "), std::string::npos) << r.output;
}

}  // namespace
}  // namespace mmbench
