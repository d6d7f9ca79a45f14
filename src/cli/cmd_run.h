// What run and render share: a run of one scenario, with its command-line overrides, written
// into an output directory, and rendered when asked (render is run with rendering on).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cli/render_options.h"
#include "scenario/scenario.h"

namespace mmbench {

struct RunOptions {
  std::string scenario;                // scenario file
  std::string out;                     // output directory; "": out/<scenario name>
  bool force = false;                  // --force: replace an existing output of mmbench
  std::optional<std::uint64_t> seed;   // overrides the scenario's seed
  std::string controller;              // overrides the scenario's controller id
  std::vector<std::string> fragments;  // scenario fragments applied before `sets`
  std::vector<std::string> sets;       // overrides "key.path=value"
  RenderOptions render;                // frames, video and composite
};

// Registers SCENARIO, --out, --seed, --controller and --set on `cmd`, storing into `o`.
void AddRunOptions(CLI::App* cmd, RunOptions& o);

// Registers SCENARIO (required unless `optional`), --seed, --controller, --with and --set on
// `cmd`, storing into `o`; returns SCENARIO and the four overrides.
std::vector<CLI::Option*> AddScenarioOptions(CLI::App* cmd, RunOptions& o, bool optional = false);

// The scenario of `o` with its overrides; prints the warnings about its metric windows when
// `warn` (a run computes the metrics, the viewer does not).
Scenario LoadRunScenario(const RunOptions& o, bool warn = true);

// Runs the scenario and writes timeseries.csv, metrics.json, scenario.resolved.yaml and, when
// rendering, frames/, video.mp4 and composite.png into the output directory, which appears only
// then. Throws CLI::RuntimeError(kExitDiverged), or kExitDegraded, after writing them when the
// run diverged or is degraded.
void Run(const RunOptions& o);

}  // namespace mmbench
