// mmbench check-claims DIR: the paper's claims, PASS, FAIL or NOT EVALUABLE, on an ablation's
// output.
#include <iostream>
#include <memory>

#include "batch/ablation.h"
#include "batch/claims.h"
#include "cli/commands.h"

namespace mmbench {

void SetupCheckClaimsCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "check-claims",
      "check the paper's claims on an ablation's output; exit 0 when all pass, 1 when one fails, "
      "5 when none fails but one cannot be evaluated");
  cmd->add_option("dir", *dir, "output directory of mmbench ablation")->required();
  cmd->callback([dir] {
    bool failed = false, unevaluable = false;
    for (const Claim& c : CheckClaims(ReadSummary(*dir + "/summary.json"))) {
      std::cout << VerdictText(c.verdict) << ' ' << c.id << ' ' << c.text;
      if (c.verdict == Verdict::kNotEvaluable) std::cout << " (missing: " << c.missing << ')';
      if (!c.evidence.empty()) std::cout << "\n     " << c.evidence;
      std::cout << '\n';
      failed = failed || c.verdict == Verdict::kFail;
      unevaluable = unevaluable || c.verdict == Verdict::kNotEvaluable;
    }
    if (failed) throw CLI::RuntimeError(kExitFailure);
    if (unevaluable) throw CLI::RuntimeError(kExitNotEvaluable);
  });
}

}  // namespace mmbench
