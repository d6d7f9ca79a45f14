// Many runs in parallel: one shared Scene (mjModel) and nominal model per scenario, one mjData
// and controller per run, results in the order of the runs whatever the number of threads.
#pragma once

#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "metrics/metrics.h"
#include "record/output_dir.h"
#include "record/timeseries.h"
#include "scenario/scenario.h"
#include "scene/scene.h"
#include "sim/episode.h"

namespace mmbench {

struct RunSpec {
  int scene = 0;      // index into the batch's scenes: the scene and nominal model to share
  Scenario scenario;  // with this run's controller and seed set
  std::string dir;    // output folder of the run, relative to the batch's output
  bool keep_timeseries = false;
};

struct RunOutcome {
  RunMetrics metrics;
  double wall_seconds = 0.0;
  std::exception_ptr failure;  // set when the run threw instead of finishing
};

// Watches one run as it runs (the command line renders runs with it): an episode observer, which
// must only read the plant, then Finish() once the episode has ended, before the run's outputs are
// written. A throw from either stops the watcher and the batch (as a failed write does), never
// the run: the numbers are those of an unwatched run.
class RunWatcher : public EpisodeObserver {
 public:
  virtual void Finish() = 0;
};

// Called on the worker thread as run `run` starts, with its spec and its shared scene: the run's
// watcher, or nullptr for none.
using WatchRun =
    std::function<std::unique_ptr<RunWatcher>(size_t run, const RunSpec& spec, const Scene& scene)>;

// What a batch runs, built as it goes: a scene when the first of its runs starts (released when
// the last one ends), a run's spec when the run starts, so that memory does not grow with the
// number of runs. The runs of a scene are best consecutive: those of other scenes in between keep
// it alive.
struct BatchPlan {
  size_t runs = 0;
  size_t scenes = 0;
  std::function<int(size_t run)> scene_of;
  std::function<Scenario(int scene)> scene;  // the scenario that builds the scene
  // the run's spec, given its scene's scenario
  std::function<RunSpec(size_t run, const Scenario& scene)> spec;
  WatchRun watch;  // optional
};

// Called after each run with (runs done, runs in all, runs failed or diverged, seconds elapsed).
using Progress = std::function<void(int, int, int, double)>;

// Called on the worker thread as each run ends, failed or not, with its index, its spec, its
// outcome and its record (empty when the run failed). Calls for different runs may overlap.
using RunDone = std::function<void(size_t, const RunSpec&, const RunOutcome&, const Timeseries&)>;

// Runs the plan on `jobs` threads. A run that throws (or whose scene or spec does) is recorded in
// its outcome's `failure` and the others go on; a throw from `done` stops the batch and is
// rethrown. With no run, `progress` is called once with (0, 0, 0, 0) and nothing is built.
void RunBatch(const BatchPlan& plan, int jobs, const RunDone& done, const Progress& progress);

// The runs of `specs` (scene i built from `scenarios[i]`), writing each run's metrics.json (and
// timeseries.csv when kept) under `out`; the outcomes in the order of the specs; the first failed
// run's exception is rethrown once the batch is over. `watch`, when given, is the plan's.
std::vector<RunOutcome> RunBatch(const std::vector<Scenario>& scenarios,
                                 const std::vector<RunSpec>& specs, int jobs, OutputDir& out,
                                 const Progress& progress, const WatchRun& watch = nullptr);

// The metrics of a run that an interrupted batch finished, read from its `metrics_json` (at its
// root, or under the key `under`): nullopt when it is not there or not whole, or when a
// wall-clock limit stopped the run (a resumed batch runs it again, under its own limit if any: a
// limit tells nothing of the run).
std::optional<RunMetrics> FinishedRun(const std::string& metrics_json,
                                      const std::string& under = "");

// Progress on stderr with an ETA: on a terminal one line rewritten in place, otherwise a line
// at every 10 % of the runs or 30 s, and at the end. `already_done` runs (resumed) are added to
// the counts shown, not to the ETA.
Progress StderrProgress(const std::string& label, int already_done = 0);

}  // namespace mmbench
