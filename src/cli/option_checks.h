// Checks of command-line numbers for CLI11's ->check(): a value outside is a usage error that
// names the option (exit 2), before anything runs.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace mmbench {

// The most threads of --jobs.
constexpr std::uint64_t kMaxJobs = 1024;

// A whole number from `lo` to `hi`, written with digits only (no sign, fraction or exponent).
CLI::Validator WholeIn(std::uint64_t lo, std::uint64_t hi);

// A finite number from `lo` to `hi`.
CLI::Validator NumberIn(double lo, double hi);

// --time-limit SECONDS of the commands that run episodes: each run's wall-clock limit
// (sim/time_limit.h), set as the option is read.
CLI::Option* AddTimeLimitOption(CLI::App* cmd);

// A file argument found from the current folder, else under mmbench's own data
// (FindDataFile: scenarios/... and models/... of an installed mmbench from any folder).
CLI::Validator DataFile();

}  // namespace mmbench
