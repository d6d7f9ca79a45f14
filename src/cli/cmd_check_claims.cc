// mmbench check-claims DIR: the paper's claims, PASS or FAIL, on an ablation's output.
#include <iostream>
#include <memory>

#include "batch/ablation.h"
#include "batch/claims.h"
#include "cli/commands.h"

namespace mmbench {

void SetupCheckClaimsCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("check-claims",
                                     "check the paper's claims on an ablation's output; exit 0 "
                                     "only when all pass");
  cmd->add_option("dir", *dir, "output directory of mmbench ablation")->required();
  cmd->callback([dir] {
    bool all = true;
    for (const Claim& c : CheckClaims(ReadSummary(*dir + "/summary.json"))) {
      std::cout << (c.pass ? "PASS " : "FAIL ") << c.id << ' ' << c.text << "\n     " << c.evidence
                << '\n';
      all = all && c.pass;
    }
    if (!all) throw CLI::RuntimeError(kExitFailure);
  });
}

}  // namespace mmbench
