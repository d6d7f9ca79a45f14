// What `mmbench tune` minimises over its training runs (docs/tuning.md): the mean of each run's
// force RMSE, capped, with a penalty for every run that did not end ok.
#pragma once

#include <vector>

#include "metrics/metrics.h"

namespace mmbench {

// The most a run's force RMSE counts (N): one run far off does not outweigh the others.
constexpr double kForceRmseCap = 20.0;

struct ObjectiveOptions {
  double penalty = 10.0;  // N added for a degraded run; a stopped one counts as cap + penalty
};

struct Score {
  double objective = 0.0;  // N
  int ok = 0, degraded = 0;
  int lost = 0;  // diverged, failed, or without a force RMSE
  int runs() const { return ok + degraded + lost; }
};

// The score of one evaluation's runs: a run ended ok counts its force RMSE (capped); a degraded
// one that plus the penalty; a diverged or failed one, or any without a force RMSE, the cap plus
// the penalty.
Score ScoreRuns(const std::vector<RunMetrics>& runs, const ObjectiveOptions& options);

}  // namespace mmbench
