// mmbench tune: a controller's declared parameters searched with NLopt, a derivative-free global
// method then a local one, to minimise the objective (tune/objective.h) over a training set of
// scenarios and seeds that no ablation evaluates on, every controller under the same budget of
// runs (docs/tuning.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tune/objective.h"

namespace mmbench {

// The training seeds are kTrainingSeedBase + 1, + 2, ...: no ablation (seeds 1..N, N at most
// kMaxAblationRuns) and no sweep point's derived seed is meant to meet them.
constexpr std::uint64_t kTrainingSeedBase = 1000000;

// The most runs a tuning may spend.
constexpr int kMaxTuneBudget = 1000000;

struct TuneOptions {
  std::string controller;
  std::vector<std::string> scenario_files;  // the training scenarios; empty: the paper's two
  int train_seeds = 2;                      // seeds per training scenario
  int budget = 0;                           // runs in all (--budget)
  std::uint64_t seed = 1;                   // the global search's random seed
  int jobs = 0;                             // threads; 0: every core
  std::string out;
  bool force = false;
  std::vector<std::string> sets;    // overrides of every training scenario
  std::vector<std::string> ranges;  // "NAME=LO:HI": a dimension's bounds
  ObjectiveOptions objective;
};

struct TuneResult {
  int evaluations = 0, runs = 0;    // spent (a point met again is not run again)
  double published = 0.0;           // objective at the published values
  double best = 0.0;                // objective at the tuned values
  std::vector<std::string> values;  // the tuned values, one per dimension
  double seconds = 0.0;             // wall-clock of this process's search
};

// Runs the search and writes under options.out: tuned.yaml (the tuned section as a scenario
// fragment, config/fragment.h), trace.csv (every evaluation), tune.json (the space, the training
// set, the methods and the result with their provenance). The folder appears when complete and
// resumes after a kill (record/output_dir.h): the evaluations in its trace are not run again.
TuneResult RunTune(const TuneOptions& options);

}  // namespace mmbench
