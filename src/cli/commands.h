// One subcommand per file: each registers its options on the app and runs when chosen.
#pragma once

#include <CLI/CLI.hpp>

namespace mmbench {

// Exit codes shared by every subcommand. kExitDiverged (a run diverged or its controller failed)
// and kExitDegraded: the outputs are written; kExitNotEvaluable: check-claims found no claim
// failing but some it cannot evaluate; kExitNoDisplay: view found no display to open its window on.
enum ExitCode {
  kExitOk = 0,
  kExitFailure = 1,
  kExitBadInput = 2,
  kExitDiverged = 3,
  kExitDegraded = 4,
  kExitNotEvaluable = 5,
  kExitNoDisplay = 6
};

// The help of --force, which every command that writes a folder has.
constexpr const char* kForceHelp =
    "replace the output directory if it exists and mmbench wrote it (never another folder)";

void SetupRunCommand(CLI::App& app);
void SetupRenderCommand(CLI::App& app);
void SetupValidateCommand(CLI::App& app);
void SetupAblationCommand(CLI::App& app);
void SetupCheckClaimsCommand(CLI::App& app);
// mmbench coupling: the validation of the dynamic-coupling model (src/studies/).
void SetupCouplingCommand(CLI::App& app);
// mmbench sweep and mmbench merge: grid sweeps, resumable and sharded (src/batch/sweep.h).
void SetupSweepCommand(CLI::App& app);
// mmbench import-urdf: a URDF robot turned into a scene and nominal model (src/robot_import/).
void SetupImportUrdfCommand(CLI::App& app);
// mmbench report: one self-contained HTML page of an output folder (src/report/).
void SetupReportCommand(CLI::App& app);
// mmbench view: an episode live in a window, or a recorded run replayed (src/view/).
void SetupViewCommand(CLI::App& app);
// mmbench tune: cmd_tune.cc
void SetupTuneCommand(CLI::App& app);

}  // namespace mmbench
