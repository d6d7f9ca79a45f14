// Writes the URDF fixtures of the import tests (tests/robot_import/test_robot.h) into the folder
// named, as seeds of the import_urdf fuzz target.
#include <iostream>

#include "robot_import/test_robot.h"
#include "support/cli.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_urdf_seeds FOLDER\n";
    return 1;
  }
  const std::filesystem::path dir = argv[1];
  mmbench::testing::WriteFile(dir / "test_arm.urdf", mmbench::testing::TestArmUrdf());
  mmbench::testing::WriteFile(dir / "ur5e_with_visuals.urdf",
                              mmbench::testing::Ur5eUrdfWithVisuals());
}
