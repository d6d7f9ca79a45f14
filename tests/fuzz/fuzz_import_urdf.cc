// Fuzz target: the URDF import (ImportUrdf). The input is the URDF, written with the meshes of
// the import tests (tests/robot_import/test_robot.h) into a temporary folder, removed after each
// input. An import writes its output folder whole or not at all, and nothing beside it.
#include <filesystem>

#include "fuzz/fuzz_target.h"
#include "robot_import/import.h"
#include "robot_import/test_robot.h"
#include "support/cli.h"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mmbench;
  static const testing::TempDir root("fuzz_import_urdf");
  const fs::path in = root.path() / "in", out = root.path() / "out";
  ImportOptions o;
  o.urdf = testing::WriteTestRobot(in, fuzz::Text(data, size)).string();
  o.out = out.string();
  o.packages = {{"test_description", (in / "robot").string()}};
  // no task layout: KDL's solver on a chain the import has already checked, and a minute an
  // input under the sanitizers (tests/robot_import/import_task_test.cc tests it)
  o.task.clear();
  const bool accepted = fuzz::Accepts([&] { ImportUrdf(o); });
  if (accepted && !fs::exists(out / "scene.xml"))
    fuzz::Fail("an accepted import without scene.xml");
  for (const auto& e : fs::directory_iterator(root.path())) {
    if (e.path() != in && !(accepted && e.path() == out))
      fuzz::Fail((accepted ? "an import wrote " : "a refused import left ") + e.path().string());
  }
  fs::remove_all(in);
  fs::remove_all(out);
  return 0;
}
