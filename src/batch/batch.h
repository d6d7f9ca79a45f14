// Many runs in parallel: one shared Scene (mjModel) and nominal model per scenario, one mjData
// and controller per run, results in the order of the specs whatever the number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "metrics/metrics.h"
#include "record/output_dir.h"
#include "scenario/scenario.h"

namespace mmbench {

struct RunSpec {
  int scene = 0;      // index into the batch's scenarios: the scene and nominal model to share
  Scenario scenario;  // with this run's controller and seed set
  std::string dir;    // output folder of the run, relative to the batch's output
  bool keep_timeseries = false;
};

struct RunOutcome {
  RunMetrics metrics;
  double wall_seconds = 0.0;
};

// Called after each run with (runs done, runs in all, runs diverged, seconds elapsed).
using Progress = std::function<void(int, int, int, double)>;

// Runs every spec on `jobs` threads. `scenarios[i]` builds the scene that specs with scene == i
// share. Each run's metrics.json (and timeseries.csv when kept) is written under `out`.
std::vector<RunOutcome> RunBatch(const std::vector<Scenario>& scenarios,
                                 const std::vector<RunSpec>& specs, int jobs, OutputDir& out,
                                 const Progress& progress);

// A progress line with an ETA on stderr, rewritten in place.
Progress StderrProgress(const std::string& label);

}  // namespace mmbench
