// mmbench sweep FILE --out DIR [--jobs J] [--shard K/N] [--time-limit S];
// mmbench merge DIR... --out DIR
#include <iostream>
#include <memory>

#include "batch/sweep.h"
#include "cli/commands.h"
#include "cli/option_checks.h"

namespace mmbench {

void SetupSweepCommand(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  auto shard = std::make_shared<std::string>("1/1");
  CLI::App* cmd = app.add_subcommand(
      "sweep", "run a sweep file's grid x controllers x seeds; resumable, in shards if asked");
  cmd->add_option("file", o->file, "sweep file (YAML)")->required()->transform(DataFile());
  cmd->add_option("--out", o->out, "output directory (re-running resumes it)")->required();
  cmd->add_flag("--force", o->force, kForceHelp);
  cmd->add_option("--jobs", o->jobs, "threads (default: every core)")->check(WholeIn(1, kMaxJobs));
  AddTimeLimitOption(cmd);
  cmd->add_option("--shard", *shard, "run only shard K of N: the runs with index % N == K-1")
      ->capture_default_str();
  cmd->callback([o, shard] {
    ParseShard(*shard, &o->shard, &o->shards);
    const SweepReport r = RunSweep(*o);
    std::cerr << "sweep: " << r.total << " runs in this shard, " << r.skipped << " already done, "
              << r.ran << " run now (" << r.failed << " failed or diverged); wrote " << o->out
              << '\n';
  });

  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* merge =
      app.add_subcommand("merge", "join the output directories of one sweep's shards");
  merge->add_option("dirs", *dirs, "sweep output directories")->required();
  merge->add_option("--out", *out, "merged output directory")->required();
  auto force = std::make_shared<bool>(false);
  merge->add_flag("--force", *force, kForceHelp);
  merge->callback([dirs, out, force] {
    MergeSweeps(*dirs, *out, *force);
    std::cerr << "merge: wrote " << *out << '\n';
  });
}

}  // namespace mmbench
