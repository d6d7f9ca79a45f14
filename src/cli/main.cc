// mmbench: a MuJoCo benchmark of motion/force controllers for mobile manipulators.
#include <mujoco/mujoco.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.h"
#include "config/problems.h"
#include "scenario/load.h"
#include "version.h"

namespace {

// MuJoCo reports instabilities through mjData's warning counters, which the episode checks;
// its console messages would only interleave with the output
void QuietWarning(const char*) {}

}  // namespace

int main(int argc, char** argv) {
  mju_user_warning = QuietWarning;

  CLI::App app{"mmbench: motion/force control of a mobile manipulator wiping a wall, in MuJoCo"};
  app.require_subcommand(1);
  // plug-ins load as the option is read, before any scenario: they add controllers and sections
  app.add_option_function<std::vector<std::string>>(
         "--plugin",
         [](const std::vector<std::string>& paths) {
           for (const std::string& path : paths) mmbench::LoadPlugin(path);
         },
         "load a controller plug-in, a shared library (docs/plugins.md; repeatable)")
      ->type_name("FILE")
      ->trigger_on_parse();
  app.fallthrough();  // --plugin also after the subcommand
  app.set_version_flag("--version", std::string("mmbench ") + MMBENCH_VERSION + " (git " +
                                        MMBENCH_GIT_COMMIT + ", MuJoCo " + mj_versionString() +
                                        ")");
  mmbench::SetupRunCommand(app);
  mmbench::SetupRenderCommand(app);
  mmbench::SetupValidateCommand(app);
  mmbench::SetupAblationCommand(app);
  mmbench::SetupCheckClaimsCommand(app);
  mmbench::SetupCouplingCommand(app);
  mmbench::SetupSweepCommand(app);
  mmbench::SetupImportUrdfCommand(app);
  mmbench::SetupReportCommand(app);
  mmbench::SetupViewCommand(app);
  mmbench::SetupTuneCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {  // a subcommand's own exit code
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {  // --help, --version, or a usage error
    return app.exit(e) == 0 ? mmbench::kExitOk : mmbench::kExitBadInput;
  } catch (const mmbench::InputError& e) {
    std::cerr << e.what();
    return mmbench::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "mmbench: " << e.what() << '\n';
    return mmbench::kExitFailure;
  }
  return mmbench::kExitOk;
}
