// A whole run from a validated scenario: scene, nominal model and controller built, episode run.
#pragma once

#include "model/nominal_model.h"
#include "record/timeseries.h"
#include "scenario/scenario.h"
#include "sim/episode.h"

namespace mmbench {

// The nominal model that the scenario's controllers use.
NominalModel MakeNominalModel(const Scenario& scenario);

// Builds everything `scenario` names and runs it, recording into `record` and reporting to
// `observer` when given.
EpisodeResult RunScenario(const Scenario& scenario, Timeseries* record,
                          EpisodeObserver* observer = nullptr);

// The same on a scene the caller built from `scenario`, for observers that need its model.
EpisodeResult RunScenario(const Scene& scene, const Scenario& scenario, Timeseries* record,
                          EpisodeObserver* observer = nullptr);

}  // namespace mmbench
