// A run's wall-clock limit: an episode past it fails at its next control tick, naming the limit;
// one not reached changes nothing; a resumed batch does not keep a run that a limit stopped.
#include "sim/time_limit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "batch/batch.h"
#include "config/problems.h"
#include "metrics/metrics.h"
#include "record/timeseries.h"
#include "record/write_file.h"
#include "scenario/load.h"
#include "sim/run_scenario.h"
#include "support/cli.h"

namespace mmbench {
namespace {

const std::string kHold = std::string(MMBENCH_SOURCE_DIR) + "/scenarios/hold.yaml";

TEST(TimeLimitTest, AnEpisodePastItsLimitFailsAtATickNamingIt) {
  const Scenario s = LoadScenario(kHold, {"duration=3600"});
  const TimeLimitScope limit(0.2);
  Timeseries record;
  const EpisodeResult result = RunScenario(s, &record);
  ASSERT_TRUE(result.status.failed()) << result.status.state;
  EXPECT_EQ(result.status.time_limit, 0.2);
  EXPECT_GT(result.status.time, 0.0);
  EXPECT_LT(result.physics_steps, 3600000);
  // at a control tick: a whole number of periods (8 physics steps of 1 ms)
  EXPECT_EQ(result.physics_steps % 8, 0);
  EXPECT_NEAR(result.status.time, 0.001 * result.physics_steps, 1e-9);
  std::ostringstream t;
  t << result.status.time;
  EXPECT_EQ(result.status.reason, "wall-clock limit of 0.2 s reached at t = " + t.str() + " s");
}

TEST(TimeLimitTest, ALimitNotReachedChangesNoNumber) {
  const Scenario s = LoadScenario(kHold, {"duration=0.5"});
  Timeseries free_run, limited;
  const EpisodeResult a = RunScenario(s, &free_run);
  EpisodeResult b;
  {
    const TimeLimitScope limit(1000);
    b = RunScenario(s, &limited);
  }
  EXPECT_EQ(TimeLimit(), 0.0);  // put back
  ASSERT_TRUE(a.status.ok() && b.status.ok());
  EXPECT_EQ(b.status.time_limit, 0.0);
  EXPECT_EQ(a.physics_steps, b.physics_steps);
  ASSERT_EQ(free_run.rows(), limited.rows());
  for (size_t r = 0; r < free_run.rows(); ++r) {
    for (size_t c = 0; c < free_run.columns().size(); ++c) {
      ASSERT_EQ(free_run.at(r, c), limited.at(r, c)) << r << ", " << c;
    }
  }
}

TEST(TimeLimitTest, OnlyFiniteLimitsFromAMillisecondAreTaken) {
  for (const double bad :
       {std::nan(""), std::numeric_limits<double>::infinity(), -1.0, 0.0, 0.0001, 2e9}) {
    try {
      CheckTimeLimit(bad, "--time-limit");
      ADD_FAILURE() << bad << " taken";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--time-limit"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(CheckTimeLimit(0.001, "--time-limit"));
  EXPECT_NO_THROW(CheckTimeLimit(5, "--time-limit"));
}

TEST(TimeLimitTest, AResumedBatchRunsAgainARunThatALimitStopped) {
  const testing::TempDir temp("time_limit_resume");
  const Scenario s = LoadScenario(kHold, {"duration=3600"});
  const auto written = [&](const EpisodeResult& result, const std::string& name) {
    const std::string path = (temp.path() / name).string();
    const RunMetrics m = ComputeMetrics(Timeseries(), s, result);
    WriteFileAtomic(path, MetricsFileJson(m, s).dump(2) + "\n");
    return path;
  };
  EpisodeResult stopped;
  stopped.status = {"failed", 1.5, TimeLimitReason(5, 1.5), 5};
  EpisodeResult failed;
  failed.status = {"failed", 1.5, "the controller failed", 0};
  const std::string by_limit = written(stopped, "limit.json");
  EXPECT_NE(testing::ReadFile(by_limit).find("\"time_limit\": 5"), std::string::npos);
  EXPECT_FALSE(FinishedRun(by_limit));
  const std::optional<RunMetrics> kept = FinishedRun(written(failed, "failed.json"));
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->status.reason, "the controller failed");
  EXPECT_EQ(kept->status.time_limit, 0.0);
}

}  // namespace
}  // namespace mmbench
