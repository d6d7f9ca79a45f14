#include "batch/batch.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "batch/shared_cache.h"
#include "controllers/registry.h"
#include "record/write_file.h"
#include "scene/compiled_scenes.h"
#include "scene/scene.h"
#include "sim/run_scenario.h"
#include "sim/stop_request.h"

namespace mmbench {

namespace {

// what the runs of one scene share, read-only
struct SharedScene {
  SharedScene(Scenario s, CompiledScenes& compiled, UrdfChains& chains)
      : scenario(std::move(s)),
        scene(scenario, compiled.Of(scenario.robot.scene, scenario.base.suspension.enabled).get()),
        nominal(MakeNominalModel(scenario, chains)) {}
  const Scenario scenario;
  const Scene scene;
  const NominalModel nominal;
};

// A run's watcher as the episode sees it: its first throw stops it and is kept for the batch,
// so that the run goes on as if unwatched.
class GuardedWatcher final : public EpisodeObserver {
 public:
  GuardedWatcher(const WatchRun& watch, size_t run, const RunSpec& spec, const Scene& scene) {
    if (!watch) return;
    try {
      watcher_ = watch(run, spec, scene);
    } catch (...) {
      failure_ = std::current_exception();
    }
  }
  void OnStep(const mjData* d, const TaskReference& reference) override {
    Guard([&] { watcher_->OnStep(d, reference); });
  }
  // Finishes and releases the watcher (on the thread that made it); the first throw of its life.
  std::exception_ptr Finish() {
    Guard([&] { watcher_->Finish(); });
    watcher_.reset();
    return failure_;
  }
  // what the episode reports to: nothing when there is no watcher
  EpisodeObserver* observer() { return watcher_ ? this : nullptr; }

 private:
  template <typename F>
  void Guard(const F& f) {
    if (failure_ || !watcher_) return;
    try {
      f();
    } catch (...) {
      failure_ = std::current_exception();
    }
  }
  std::unique_ptr<RunWatcher> watcher_;
  std::exception_ptr failure_;
};

}  // namespace

std::optional<RunMetrics> FinishedRun(const std::string& metrics_json, const std::string& under) {
  std::ifstream in(metrics_json);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    RunMetrics m = MetricsFromJson(under.empty() ? j : j.at(under));
    if (m.status.time_limit > 0.0) return std::nullopt;  // says nothing of the run
    return m;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

void RunBatch(const BatchPlan& plan, int jobs, const RunDone& done, const Progress& progress) {
  if (plan.runs == 0) {  // a resumed batch with every run done: say so, build nothing
    if (progress) progress(0, 0, 0, 0.0);
    return;
  }
  std::vector<int> runs_of_scene(plan.scenes, 0);
  for (size_t i = 0; i < plan.runs; ++i) ++runs_of_scene[plan.scene_of(i)];
  SharedCache<SharedScene> scenes(std::move(runs_of_scene));
  CompiledScenes compiled;  // the scenes' MJCF files, each compiled once
  UrdfChains chains;        // and their nominal models' URDF files, each parsed once
  std::atomic<size_t> next{0};
  std::atomic<int> finished{0}, failed{0};
  std::mutex report;
  std::exception_ptr callback_failure;
  const auto start = std::chrono::steady_clock::now();
  const auto worker = [&] {
    for (size_t i = next++; i < plan.runs && !StopRequested(); i = next++) {
      // the run itself: a throw is this run's failure, not the batch's
      RunSpec spec;
      RunOutcome outcome;
      Timeseries record;
      // held until the watcher has finished: it draws the scene's model to the end
      std::shared_ptr<const SharedScene> shared;
      std::optional<GuardedWatcher> watcher;
      try {
        const int scene = plan.scene_of(i);
        shared = scenes.Acquire(scene, [&] {
          return std::make_shared<const SharedScene>(plan.scene(scene), compiled, chains);
        });
        spec = plan.spec(i, shared->scenario);
        record = Timeseries(shared->scene.index().arm_joints());
        const Scenario& s = spec.scenario;
        const std::unique_ptr<Controller> controller = MakeController(s.control.controller, s);
        watcher.emplace(plan.watch, i, spec, shared->scene);
        const auto t0 = std::chrono::steady_clock::now();
        const EpisodeResult result = RunEpisode(shared->scene, shared->nominal, s, *controller,
                                                &record, watcher->observer());
        if (StopRequested()) break;  // cut short: neither recorded nor counted
        outcome.metrics = ComputeMetrics(record, s, result);
        outcome.wall_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!result.status.ok()) ++failed;
      } catch (...) {
        outcome.failure = std::current_exception();
        ++failed;
      }
      // its watcher's end, then its outputs: a throw in either (a write failed) stops the batch
      try {
        if (watcher) {
          if (const std::exception_ptr failure = watcher->Finish()) std::rethrow_exception(failure);
        }
        if (done) done(i, spec, outcome, record);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(report);
        if (!callback_failure) callback_failure = std::current_exception();
        next = plan.runs;
      }
      const int n = ++finished;
      const std::lock_guard<std::mutex> lock(report);
      if (progress) {
        progress(n, static_cast<int>(plan.runs), failed.load(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (callback_failure) std::rethrow_exception(callback_failure);
  ThrowIfStopRequested();
}

std::vector<RunOutcome> RunBatch(const std::vector<Scenario>& scenarios,
                                 const std::vector<RunSpec>& specs, int jobs, OutputDir& out,
                                 const Progress& progress, const WatchRun& watch) {
  BatchPlan plan;
  plan.runs = specs.size();
  plan.scenes = scenarios.size();
  plan.scene_of = [&](size_t i) { return specs[i].scene; };
  plan.scene = [&](int scene) { return scenarios[scene]; };
  plan.spec = [&](size_t i, const Scenario&) { return specs[i]; };
  plan.watch = watch;
  std::vector<RunOutcome> outcomes(specs.size());
  const RunDone write = [&](size_t i, const RunSpec& spec, const RunOutcome& outcome,
                            const Timeseries& record) {
    outcomes[i] = outcome;
    if (outcome.failure) return;
    if (spec.keep_timeseries) record.WriteCsv(out.File(spec.dir + "/timeseries.csv"));
    // last: a run whose metrics.json is there is finished (a resumed ablation keeps it)
    WriteFileAtomic(out.File(spec.dir + "/metrics.json"),
                    MetricsFileJson(outcome.metrics, spec.scenario).dump(2) + "\n");
  };
  RunBatch(plan, jobs, write, progress);
  for (const RunOutcome& o : outcomes) {
    if (o.failure) std::rethrow_exception(o.failure);
  }
  return outcomes;
}

Progress StderrProgress(const std::string& label, int already_done) {
  // on a terminal one line rewritten in place; otherwise (a log) a line every 10 % or 30 s
  const bool tty = isatty(STDERR_FILENO);
  int shown = 0;  // runs done at the last line
  double shown_at = 0.0;
  return [=](int done, int total, int diverged, double elapsed) mutable {
    const bool last = done == total;
    if (!tty && !last && (done - shown) * 10 < total && elapsed - shown_at < 30.0) return;
    shown = done;
    shown_at = elapsed;
    const double eta = done ? elapsed * (total - done) / done : 0.0;
    std::cerr << (tty ? "\r" : "") << label << ": " << already_done + done << '/'
              << already_done + total << " runs, " << diverged << " failed or diverged, "
              << static_cast<int>(elapsed) << " s elapsed, ETA " << static_cast<int>(eta + 0.5)
              << " s" << (tty && !last ? "   " : "\n") << std::flush;
  };
}

}  // namespace mmbench
