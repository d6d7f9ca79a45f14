// mmbench run SCENARIO [--out DIR] [--seed N] [--controller ID] [--set key=value ...]
//   [--time-limit S] [--render ...]
#include "cli/cmd_run.h"

#include <iostream>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "cli/option_checks.h"
#include "config/fragment.h"
#include "controllers/registry.h"
#include "metrics/metrics.h"
#include "record/output_dir.h"
#include "record/timeseries.h"
#include "record/write_file.h"
#include "scenario/load.h"
#include "scenario/run_overrides.h"
#include "sim/run_scenario.h"

namespace mmbench {
Scenario LoadRunScenario(const RunOptions& o, bool warn) {
  const Scenario scenario = LoadScenario(
      o.scenario, RunOverrides(WithFragments(o.fragments, o.sets), o.seed, o.controller));
  if (warn) {
    for (const std::string& w : WindowWarnings(scenario)) std::cerr << "warning: " << w << '\n';
  }
  return scenario;
}

void Run(const RunOptions& o) {
  const Scenario scenario = LoadRunScenario(o);
  const Scene scene(scenario);
  // without --out: out/<the scenario's name> (a safe name, checked when it was read)
  const std::string dir = o.out.empty() ? "out/" + scenario.name : o.out;
  OutputDir out(dir, {o.render.enabled ? "render" : "run", o.force});
  const std::unique_ptr<RenderSession> render =
      MakeRenderSession(o.render, scene, scenario, out.staging());

  Timeseries record(scene.index().arm_joints());
  const EpisodeResult result = RunScenario(scene, scenario, &record, render.get());
  const std::string rendered = render ? render->Finish() : "";

  const RunMetrics metrics = ComputeMetrics(record, scenario, result);
  record.WriteCsv(out.File("timeseries.csv"));
  WriteFileAtomic(out.File("metrics.json"), MetricsFileJson(metrics, scenario).dump(2) + "\n");
  const std::string resolved = out.File("scenario.resolved.yaml");
  WriteFileAtomic(resolved, ResolvedYaml(scenario, resolved));
  out.Commit();

  std::cerr << "mmbench run: " << scenario.name << " (" << scenario.control.controller << ", seed "
            << scenario.seed << "): " << metrics.status.state;
  if (metrics.status.stopped()) std::cerr << " at t = " << metrics.status.time << " s";
  if (!metrics.status.ok()) std::cerr << ": " << metrics.status.reason;
  std::cerr << "; " << result.physics_steps << " steps in " << result.wall_seconds << " s ("
            << result.realtime_factor << "x real time); wrote " << dir << '\n'
            << rendered;
  if (metrics.status.stopped()) throw CLI::RuntimeError(kExitDiverged);
  if (!metrics.status.ok()) throw CLI::RuntimeError(kExitDegraded);
}

std::vector<CLI::Option*> AddScenarioOptions(CLI::App* cmd, RunOptions& o, bool optional) {
  CLI::Option* scenario =
      cmd->add_option("scenario", o.scenario, "scenario file (YAML)")->transform(DataFile());
  if (!optional) scenario->required();
  std::string ids;
  for (const std::string& id : ControllerIds()) ids += (ids.empty() ? "" : ", ") + id;
  return {
      scenario,
      cmd->add_option("--seed", o.seed, "override the scenario's seed")
          ->check(WholeIn(0, UINT64_MAX)),
      cmd->add_option("--controller", o.controller, "override the scenario's controller: " + ids),
      cmd->add_option("--with", o.fragments,
                      "a scenario fragment (e.g. mmbench tune's tuned.yaml) applied before --set "
                      "(repeatable)"),
      cmd->add_option("--set", o.sets, "override a scenario value, key.path=value (repeatable)")};
}

void AddRunOptions(CLI::App* cmd, RunOptions& o) {
  AddScenarioOptions(cmd, o);
  cmd->add_option("--out", o.out,
                  "output directory (created when the run is complete; default: out/ and the "
                  "scenario's name)");
  cmd->add_flag("--force", o.force, kForceHelp);
}

void SetupRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "run one scenario and record its time series");
  AddRunOptions(cmd, *o);
  AddTimeLimitOption(cmd);
  CLI::Option* render = cmd->add_flag("--render", o->render.enabled,
                                      "also render frames, video and composite (see render)");
  AddRenderOptions(cmd, o->render, render);
  cmd->callback([o] { Run(*o); });
}

}  // namespace mmbench
