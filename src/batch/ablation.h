// The paper's ablation: scenarios x controllers x seeds, run in parallel, with a summary of every
// run that the tables and the claim checks read.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/metrics.h"

namespace mmbench {

struct AblationOptions {
  std::vector<std::string> scenario_files;  // empty: the paper's two (scenarios/paper/)
  std::vector<std::string> controllers{"C1", "C2", "C3", "C4"};
  int seeds = 10;                      // seeds 1..seeds
  int jobs = 0;                        // threads; 0: every core
  std::string out;                     // output directory
  bool force = false;                  // --force: replace an existing output of mmbench
  std::string timeseries = "first";    // per-run time series kept: none | first (seed 1) | all
  std::vector<std::string> overrides;  // --set key=value, applied to every scenario
  std::vector<std::string> baselines;  // of the paired differences; empty: C2 and C4
};

struct AblationRun {
  std::string scenario;  // the scenario's name
  std::string controller;
  std::uint64_t seed = 0;
  RunMetrics metrics;
  double wall_seconds = 0.0;
};

struct Ablation {
  std::vector<std::string> scenarios;    // names, in the order given
  std::vector<std::string> controllers;  // in table order: C4, C3, C2, C1, then any others
  std::vector<AblationRun> runs;
  double wall_seconds = 0.0;  // the whole batch
  int jobs = 1;
  // "mmbench 0.1.0 (git ...), MuJoCo 2.2.2; scenario hashes: low_dynamic 1a2b..., ..."
  std::string provenance;
  std::vector<std::string> scenario_hashes;  // per scenario, in the order of `scenarios`
};

// The paper's scenario files in this source tree.
std::vector<std::string> PaperScenarios();

// Runs the ablation and writes, under options.out: runs/<scenario>/<controller>/seed_<n>/,
// summary.json, table.md, table.csv, table.tex, and the paired differences against the
// baselines, paired.md and paired.csv (batch/paired.h). The directory appears when complete
// (record/output_dir.h). Resumable: after a crash or a kill the same ablation (the same build,
// resolved scenarios, controllers, seeds and --timeseries) keeps the runs it finished.
Ablation RunAblation(const AblationOptions& options);

nlohmann::json SummaryJson(const Ablation& ablation);
// Reads a summary.json; throws InputError naming the file when it is not one.
Ablation ReadSummary(const std::string& path);

}  // namespace mmbench
