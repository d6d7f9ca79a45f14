// scenarios/paper/experiment_rigid_wall.yaml: C1 holds the ramped 5 N on the rigid wall while the
// base drives along it; with the paper's own torque limits the UR5e cannot even hold itself.
#include <gtest/gtest.h>

#include "record/timeseries.h"
#include "scenario/load.h"
#include "sim/run_scenario.h"

namespace mmbench {
namespace {

const std::string kExperiment =
    std::string(MMBENCH_SOURCE_DIR) + "/scenarios/paper/experiment_rigid_wall.yaml";

TEST(ExperimentTest, C1PressesTheRigidWallWithTheRampedForce) {
  const Scenario s = LoadScenario(kExperiment, {"duration=20"});
  Timeseries record;
  const EpisodeResult result = RunScenario(s, &record);
  ASSERT_TRUE(result.status.ok()) << result.status.reason;
  // from the end of the ramp (12 s), with the base driving from 14 s
  double sum = 0.0;
  int n = 0;
  for (size_t r = 0; r < record.rows(); ++r) {
    if (record.at(r, record.Column("t")) < 13.0) continue;
    EXPECT_GT(record.at(r, record.Column("wall_force")), 0.0) << "contact lost at row " << r;
    sum += record.at(r, record.Column("wall_force"));
    ++n;
  }
  EXPECT_NEAR(sum / n, 5.0, 0.5);
}

TEST(ExperimentTest, ThePapersTorqueLimitsCannotHoldAUr5e) {
  const Scenario s = LoadScenario(kExperiment, {"duration=5", "robot.torque_limits=[6,6,3,2,2,2]"});
  const EpisodeResult result = RunScenario(s, nullptr);
  EXPECT_FALSE(result.status.ok());
  EXPECT_LT(result.status.time, 2.0);
}

}  // namespace
}  // namespace mmbench
