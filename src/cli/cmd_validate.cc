// mmbench validate FILE...: checks scenario files without running them.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "config/problems.h"
#include "scenario/load.h"

namespace mmbench {

void SetupValidateCommand(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("validate", "check scenario files without running them");
  cmd->add_option("files", *files, "scenario files (YAML)")->required();
  cmd->callback([files] {
    bool all_ok = true;
    for (const std::string& f : *files) {
      try {
        LoadScenario(f);
        std::cout << f << ": ok\n";
      } catch (const InputError& e) {
        std::cerr << e.what();
        all_ok = false;
      }
    }
    if (!all_ok) throw CLI::RuntimeError(kExitBadInput);
  });
}

}  // namespace mmbench
