// The paper's ablation: scenarios x controllers x seeds, run in parallel, with a summary of every
// run that the tables and the claim checks read.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "batch/batch.h"
#include "metrics/metrics.h"

namespace mmbench {

struct Ablation;

// What watches chosen runs of an ablation as they run, and adds to its folder after them (the
// command line renders with it: src/cli/ablation_render.h). Its calls may come from several
// threads at once, except Check and Finish.
class AblationWatch {
 public:
  virtual ~AblationWatch() = default;
  // What it writes, made part of the ablation's identity: a resumed ablation kept the outputs of
  // one that wrote the same.
  virtual std::string Identity() const = 0;
  // Checks it against every scenario (controller and seed not yet set) before anything runs;
  // throws InputError.
  virtual void Check(const Scenario& scenario) = 0;
  // Whether it watches the run of `controller` on `seed` of the scenario named `scenario`.
  virtual bool Watches(const std::string& scenario, const std::string& controller,
                       std::uint64_t seed) const = 0;
  // The watcher of a run it watches, as the run starts, on its worker thread: `spec` the run's,
  // `dir` its folder in the staging folder (created).
  virtual std::unique_ptr<RunWatcher> Watch(const RunSpec& spec, const Scene& scene,
                                            const std::string& dir) = 0;
  // After every run, before the tables: adds what it makes of the runs under `staging` (the
  // ablation's folder before it appears), on `jobs` threads.
  virtual void Finish(const Ablation& ablation, const std::string& staging, int jobs) = 0;
};

// The most runs an ablation holds (scenarios x controllers x seeds), every one a scenario in
// memory; checked before any is made.
constexpr int kMaxAblationRuns = 100000;

struct AblationOptions {
  std::vector<std::string> scenario_files;  // empty: the paper's two (scenarios/paper/)
  std::vector<std::string> controllers{"C1", "C2", "C3", "C4"};
  int seeds = 10;                      // seeds 1..seeds
  int jobs = 0;                        // threads; 0: every core
  std::string out;                     // output directory
  bool force = false;                  // --force: replace an existing output of mmbench
  std::string timeseries = "first";    // per-run time series kept: none | first (seed 1) | all
  std::vector<std::string> overrides;  // --set key=value, applied to every scenario
  // --variant LABEL=FILE: a column LABEL, the controller that the scenario fragment FILE names
  // (config/fragment.h) with the fragment's values, over every other override
  std::vector<std::string> variants;
  std::vector<std::string> baselines;  // of the paired differences; empty: C2 and C4
  // optional: watches chosen runs (the command line renders them), never their numbers
  std::shared_ptr<AblationWatch> watch;
};

struct AblationRun {
  std::string scenario;  // the scenario's name
  std::string controller;
  std::uint64_t seed = 0;
  RunMetrics metrics;
  double wall_seconds = 0.0;
};

struct Ablation {
  std::vector<std::string> scenarios;  // names, in the order given
  // in table order: C4, C3, C2, C1, then any others, then the variants' labels
  std::vector<std::string> controllers;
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
// variants/<label>.txt (each variant's overrides, one a line), summary.json, table.md, table.csv, table.tex, and the paired differences against the
// baselines, paired.md and paired.csv (batch/paired.h). The directory appears when complete
// (record/output_dir.h). Resumable: after a crash or a kill the same ablation (the same build,
// resolved scenarios, controllers, seeds, --timeseries and watch) keeps the runs it finished. The
// watched runs start first.
Ablation RunAblation(const AblationOptions& options);

nlohmann::json SummaryJson(const Ablation& ablation);
// Reads a summary.json; throws InputError naming the file when it is not one.
Ablation ReadSummary(const std::string& path);
// The same for its text, read from `path`.
Ablation SummaryFromText(const std::string& text, const std::string& path);

}  // namespace mmbench
