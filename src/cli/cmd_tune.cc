// mmbench tune CONTROLLER --budget N [--seed S] [--scenario FILE ...] [--train-seeds K]
//   [--jobs J] [--out DIR] [--range NAME=LO:HI ...] [--set key=value ...] [--with FILE ...]
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/option_checks.h"
#include "config/fragment.h"
#include "tune/tune.h"

namespace mmbench {

void SetupTuneCommand(CLI::App& app) {
  auto o = std::make_shared<TuneOptions>();
  auto with = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand(
      "tune",
      "search a controller's declared parameters (NLopt: CRS2 global, then BOBYQA local) for the "
      "least force error over training runs, under a budget of runs (docs/tuning.md)");
  cmd->add_option("controller", o->controller, "the controller id")->required();
  cmd->add_option("--budget", o->budget, "runs to spend in all (every controller the same)")
      ->required()
      ->check(WholeIn(1, kMaxTuneBudget));
  cmd->add_option("--seed", o->seed, "the global search's random seed")
      ->capture_default_str()
      ->check(WholeIn(0, UINT32_MAX));
  cmd->add_option("--scenario", o->scenario_files,
                  "a training scenario (repeatable; default: scenarios/paper/low_dynamic.yaml, "
                  "high_dynamic.yaml)")
      ->transform(DataFile());
  cmd->add_option("--train-seeds", o->train_seeds,
                  "seeds per training scenario, 1000001 up (never an ablation's)")
      ->capture_default_str()
      ->check(WholeIn(1, 1000));
  cmd->add_option("--jobs", o->jobs, "threads (default: every core)")->check(WholeIn(1, kMaxJobs));
  cmd->add_option("--out", o->out,
                  "output directory (appears when complete; the same command "
                  "resumes a kill; default: out/tune/CONTROLLER)");
  cmd->add_flag("--force", o->force, kForceHelp);
  cmd->add_option("--range", o->ranges,
                  "NAME=LO:HI: new bounds of a dimension, NAME as tune.json names it "
                  "(e.g. task_control.K_d[0,1,2]=50:1000)");
  cmd->add_option("--penalty", o->objective.penalty,
                  "N added to the objective for each run not ended ok")
      ->capture_default_str();
  cmd->add_option("--with", *with,
                  "a scenario fragment applied to every training scenario "
                  "before --set (repeatable)");
  cmd->add_option("--set", o->sets, "override a value of every training scenario, key.path=value");
  cmd->callback([o, with] {
    o->sets = WithFragments(*with, o->sets);
    if (o->out.empty()) o->out = "out/tune/" + o->controller;
    const TuneResult r = RunTune(*o);
    std::cout << "tune " << o->controller << ": objective " << r.best << " N (published "
              << r.published << " N) after " << r.evaluations << " evaluations, " << r.runs
              << " runs, in " << r.seconds << " s; wrote " << o->out
              << "\nuse it: mmbench run SCENARIO --with " << o->out << "/tuned.yaml\n";
  });
}

}  // namespace mmbench
