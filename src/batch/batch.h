// Many runs in parallel: one shared Scene (mjModel) and nominal model per scenario, one mjData
// and controller per run, results in the order of the specs whatever the number of threads.
#pragma once

#include <cstdint>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "metrics/metrics.h"
#include "record/output_dir.h"
#include "record/timeseries.h"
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
  std::exception_ptr failure;  // set when the run threw instead of finishing
};

// Called after each run with (runs done, runs in all, runs failed or diverged, seconds elapsed).
using Progress = std::function<void(int, int, int, double)>;

// Called on the worker thread as each run ends, failed or not, with the index of its spec, its
// outcome and its record (empty when the run failed). Calls for different runs may overlap.
using RunDone = std::function<void(size_t, const RunOutcome&, const Timeseries&)>;

// Runs every spec on `jobs` threads. `scenarios[i]` builds the scene that specs with scene == i
// share. A run that throws is recorded in its outcome's `failure` and the others go on. With no
// spec, `progress` is called once with (0, 0, 0, 0) and nothing is built.
std::vector<RunOutcome> RunBatch(const std::vector<Scenario>& scenarios,
                                 const std::vector<RunSpec>& specs, int jobs, const RunDone& done,
                                 const Progress& progress);

// The same, writing each run's metrics.json (and timeseries.csv when kept) under `out`; the
// first failed run's exception is rethrown once the batch is over.
std::vector<RunOutcome> RunBatch(const std::vector<Scenario>& scenarios,
                                 const std::vector<RunSpec>& specs, int jobs, OutputDir& out,
                                 const Progress& progress);

// Progress on stderr with an ETA: on a terminal one line rewritten in place, otherwise a line
// at every 10 % of the runs or 30 s, and at the end. `already_done` runs (resumed) are added to
// the counts shown, not to the ETA.
Progress StderrProgress(const std::string& label, int already_done = 0);

}  // namespace mmbench
