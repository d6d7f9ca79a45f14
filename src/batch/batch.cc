#include "batch/batch.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

#include "controllers/registry.h"
#include "record/write_file.h"
#include "scene/scene.h"
#include "sim/run_scenario.h"

namespace mmbench {

std::vector<RunOutcome> RunBatch(const std::vector<Scenario>& scenarios,
                                 const std::vector<RunSpec>& specs, int jobs, const RunDone& done,
                                 const Progress& progress) {
  if (specs.empty()) {  // a resumed batch with every run done: say so, build nothing
    if (progress) progress(0, 0, 0, 0.0);
    return {};
  }
  // the constant parts, built once and shared read-only by every worker
  std::vector<std::unique_ptr<Scene>> scenes;
  std::vector<std::unique_ptr<NominalModel>> nominals;
  for (const Scenario& s : scenarios) {
    scenes.push_back(std::make_unique<Scene>(s));
    nominals.push_back(std::make_unique<NominalModel>(MakeNominalModel(s)));
  }

  std::vector<RunOutcome> outcomes(specs.size());
  std::atomic<size_t> next{0};
  std::atomic<int> finished{0}, failed{0};
  std::mutex report;
  std::exception_ptr callback_failure;
  const auto start = std::chrono::steady_clock::now();
  const auto worker = [&] {
    for (size_t i = next++; i < specs.size(); i = next++) {
      // the run itself: a throw is this run's failure, not the batch's
      Timeseries record;
      try {
        const RunSpec& spec = specs[i];
        const Scenario& s = spec.scenario;
        const std::unique_ptr<Controller> controller = MakeController(s.control.controller, s);
        const auto t0 = std::chrono::steady_clock::now();
        const EpisodeResult result =
            RunEpisode(*scenes[spec.scene], *nominals[spec.scene], s, *controller, &record);
        outcomes[i].metrics = ComputeMetrics(record, s, result);
        outcomes[i].wall_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!result.status.ok()) ++failed;
      } catch (...) {
        outcomes[i].failure = std::current_exception();
        ++failed;
      }
      // its outputs: a throw here (a write failed) stops the batch
      try {
        if (done) done(i, outcomes[i], record);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(report);
        if (!callback_failure) callback_failure = std::current_exception();
        next = specs.size();
      }
      const int n = ++finished;
      const std::lock_guard<std::mutex> lock(report);
      if (progress) {
        progress(n, static_cast<int>(specs.size()), failed.load(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (callback_failure) std::rethrow_exception(callback_failure);
  return outcomes;
}

std::vector<RunOutcome> RunBatch(const std::vector<Scenario>& scenarios,
                                 const std::vector<RunSpec>& specs, int jobs, OutputDir& out,
                                 const Progress& progress) {
  const RunDone write = [&](size_t i, const RunOutcome& outcome, const Timeseries& record) {
    if (outcome.failure) return;
    const RunSpec& spec = specs[i];
    if (spec.keep_timeseries) record.WriteCsv(out.File(spec.dir + "/timeseries.csv"));
    // last: a run whose metrics.json is there is finished (a resumed ablation keeps it)
    WriteFileAtomic(out.File(spec.dir + "/metrics.json"),
                    MetricsFileJson(outcome.metrics, spec.scenario).dump(2) + "\n");
  };
  std::vector<RunOutcome> outcomes = RunBatch(scenarios, specs, jobs, write, progress);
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
