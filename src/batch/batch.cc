#include "batch/batch.h"

#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

#include "controllers/registry.h"
#include "scene/scene.h"
#include "sim/run_scenario.h"

namespace mmbench {

std::vector<RunOutcome> RunBatch(const std::vector<Scenario>& scenarios,
                                 const std::vector<RunSpec>& specs, int jobs, OutputDir& out,
                                 const Progress& progress) {
  // the constant parts, built once and shared read-only by every worker
  std::vector<std::unique_ptr<Scene>> scenes;
  std::vector<std::unique_ptr<NominalModel>> nominals;
  for (const Scenario& s : scenarios) {
    scenes.push_back(std::make_unique<Scene>(s));
    nominals.push_back(std::make_unique<NominalModel>(MakeNominalModel(s)));
  }

  std::vector<RunOutcome> outcomes(specs.size());
  std::atomic<size_t> next{0};
  std::atomic<int> done{0}, diverged{0};
  std::mutex report;
  std::exception_ptr failure;
  const auto start = std::chrono::steady_clock::now();
  const auto worker = [&] {
    for (size_t i = next++; i < specs.size(); i = next++) {
      try {
        const RunSpec& spec = specs[i];
        const Scenario& s = spec.scenario;
        const std::unique_ptr<Controller> controller = MakeController(s.control.controller, s);
        Timeseries record;
        const auto t0 = std::chrono::steady_clock::now();
        const EpisodeResult result =
            RunEpisode(*scenes[spec.scene], *nominals[spec.scene], s, *controller, &record);
        outcomes[i].metrics = ComputeMetrics(record, s, result);
        outcomes[i].wall_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::ofstream(out.File(spec.dir + "/metrics.json"))
            << ToJson(outcomes[i].metrics).dump(2) << '\n';
        if (spec.keep_timeseries) record.WriteCsv(out.File(spec.dir + "/timeseries.csv"));
        if (!result.status.ok()) ++diverged;
      } catch (...) {
        const std::lock_guard<std::mutex> lock(report);
        if (!failure) failure = std::current_exception();
        next = specs.size();
      }
      const int n = ++done;
      const std::lock_guard<std::mutex> lock(report);
      if (progress) {
        progress(n, static_cast<int>(specs.size()), diverged.load(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return outcomes;
}

Progress StderrProgress(const std::string& label) {
  return [label](int done, int total, int diverged, double elapsed) {
    const double eta = done ? elapsed * (total - done) / done : 0.0;
    std::cerr << '\r' << label << ": " << done << '/' << total << " runs, " << diverged
              << " diverged, " << static_cast<int>(elapsed) << " s elapsed, ETA "
              << static_cast<int>(eta + 0.5) << " s   " << (done == total ? "\n" : "")
              << std::flush;
  };
}

}  // namespace mmbench
