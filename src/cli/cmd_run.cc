// mmbench run SCENARIO --out DIR [--seed N] [--controller ID] [--set key=value ...]
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "record/output_dir.h"
#include "record/timeseries.h"
#include "scenario/load.h"
#include "sim/run_scenario.h"

namespace mmbench {
namespace {

struct RunOptions {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed;
  std::string controller;
  std::vector<std::string> sets;
};

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error(path + ": write failed");
}

void Run(const RunOptions& o) {
  std::vector<std::string> overrides = o.sets;
  if (o.seed) overrides.push_back("seed=" + std::to_string(*o.seed));
  if (!o.controller.empty()) overrides.push_back("control.controller=" + o.controller);
  const Scenario scenario = LoadScenario(o.scenario, overrides);

  Timeseries record;
  const EpisodeResult result = RunScenario(scenario, &record);

  OutputDir out(o.out);
  record.WriteCsv(out.File("timeseries.csv"));
  WriteText(out.File("scenario.resolved.yaml"), ResolvedYaml(scenario));
  out.Commit();

  std::cerr << "mmbench run: " << scenario.name << " (" << scenario.control.controller << ", seed "
            << scenario.seed << "): " << result.status.state;
  if (!result.status.ok()) {
    std::cerr << " at t = " << result.status.time << " s: " << result.status.reason;
  }
  std::cerr << "; " << result.physics_steps << " steps in " << result.wall_seconds << " s ("
            << result.realtime_factor << "x real time); wrote " << o.out << '\n';
  if (!result.status.ok()) throw CLI::RuntimeError(kExitDiverged);
}

}  // namespace

void SetupRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "run one scenario and record its time series");
  cmd->add_option("scenario", o->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--out", o->out, "output directory (created when the run is complete)")
      ->required();
  cmd->add_option("--seed", o->seed, "override the scenario's seed");
  cmd->add_option("--controller", o->controller, "override the scenario's controller id");
  cmd->add_option("--set", o->sets, "override a scenario value, key.path=value (repeatable)");
  cmd->callback([o] { Run(*o); });
}

}  // namespace mmbench
