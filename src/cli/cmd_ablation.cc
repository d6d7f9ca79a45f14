// mmbench ablation [SCENARIO...] [--controllers C1,C2,C3,C4] [--seeds N] [--jobs J] [--out DIR]
//   [--time-limit S]
//   [--render [--fps 30] [--size 640x360] [--camera NAME] [--from T0] [--to T1] [--composite ...]]
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "batch/ablation.h"
#include "cli/ablation_render.h"
#include "cli/commands.h"
#include "cli/option_checks.h"
#include "config/fragment.h"

namespace mmbench {

void SetupAblationCommand(CLI::App& app) {
  auto o = std::make_shared<AblationOptions>();
  o->out = "out/ablation";
  CLI::App* cmd = app.add_subcommand(
      "ablation",
      "run scenarios x controllers x seeds in parallel and tabulate the force tracking");
  cmd->add_option("scenarios", o->scenario_files,
                  "scenario files (default: scenarios/paper/low_dynamic.yaml, high_dynamic.yaml)")
      ->transform(DataFile());
  cmd->add_option("--controllers", o->controllers, "controller ids, comma separated")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--seeds", o->seeds, "seeds 1..N per scenario and controller")
      ->capture_default_str()
      ->check(WholeIn(1, kMaxAblationRuns));
  cmd->add_option("--jobs", o->jobs, "threads (default: every core)")->check(WholeIn(1, kMaxJobs));
  AddTimeLimitOption(cmd);
  cmd->add_option("--out", o->out,
                  "output directory (appears when complete; the same command resumes a crash)")
      ->capture_default_str();
  cmd->add_flag("--force", o->force, kForceHelp);
  cmd->add_option("--timeseries", o->timeseries, "per-run time series kept: none, first, all")
      ->capture_default_str();
  auto with = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--with", *with,
                  "a scenario fragment (e.g. mmbench tune's tuned.yaml) applied to every "
                  "scenario before --set (repeatable)");
  cmd->add_option("--set", o->overrides, "override a value of every scenario, key.path=value");
  cmd->add_option("--variant", o->variants,
                  "LABEL=FILE: a column LABEL running the controller that the scenario fragment "
                  "FILE names with its values (repeatable)");
  cmd->add_option("--baselines", o->baselines,
                  "controllers every other is paired against by seed, comma separated; 'best': the "
                  "lowest mean force RMSE ranked in every scenario (default: C2 and C4 where run, "
                  "else the first)")
      ->delimiter(',');
  auto render = std::make_shared<RenderOptions>();
  render->size = "640x360";  // the grid of C1-C4 then 1280x720
  render->default_composite = 4;
  CLI::Option* enable = cmd->add_flag(
      "--render", render->enabled,
      "also render seed 1 of every scenario and controller (frames, video, composite) and the "
      "controllers side by side per scenario (side_by_side/)");
  AddRenderOptions(cmd, *render, enable);
  cmd->callback([o, render, with] {
    o->overrides = WithFragments(*with, o->overrides);
    std::shared_ptr<AblationRender> watch;
    if (render->enabled) watch = std::make_shared<AblationRender>(*render, o->controllers);
    o->watch = watch;
    const Ablation a = RunAblation(*o);
    std::ifstream table(o->out + "/table.md");
    std::cout << table.rdbuf() << '\n';
    if (watch) std::cerr << watch->Report();
    double run_seconds = 0.0, simulated = 0.0;
    for (const AblationRun& r : a.runs) run_seconds += r.wall_seconds;
    for (const AblationRun& r : a.runs) simulated += r.metrics.realtime_factor * r.wall_seconds;
    std::cerr << "ablation: " << a.runs.size() << " runs in " << a.wall_seconds << " s on "
              << a.jobs << " threads";
    // runs resumed from an interrupted ablation took no time now
    if (run_seconds > 0) std::cerr << "; mean real-time factor per run " << simulated / run_seconds;
    std::cerr << "; wrote " << o->out << '\n';
  });
}

}  // namespace mmbench
