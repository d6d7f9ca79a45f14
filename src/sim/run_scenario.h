// A whole run from a validated scenario: scene, nominal model and controller built, episode run.
#pragma once

#include <memory>

#include "model/nominal_model.h"
#include "model/urdf_chain.h"
#include "record/timeseries.h"
#include "scenario/scenario.h"
#include "sim/episode.h"

namespace mmbench {

// The nominal model that the scenario's controllers use; its chain from `chains` when given.
NominalModel MakeNominalModel(const Scenario& scenario);
NominalModel MakeNominalModel(const Scenario& scenario, UrdfChains& chains);

// Builds everything `scenario` names and runs it, recording into `record` and reporting to
// `observer` when given.
EpisodeResult RunScenario(const Scenario& scenario, Timeseries* record,
                          EpisodeObserver* observer = nullptr);

// The same on a scene the caller built from `scenario`, for observers that need its model.
EpisodeResult RunScenario(const Scene& scene, const Scenario& scenario, Timeseries* record,
                          EpisodeObserver* observer = nullptr);

// The run that RunScenario makes, for a caller that steps it itself (the viewer): the nominal
// model, the controller and the episode of `scenario` on `scene` (both must outlive it).
class ScenarioEpisode {
 public:
  ScenarioEpisode(const Scene& scene, const Scenario& scenario, Timeseries* record = nullptr,
                  EpisodeObserver* observer = nullptr);
  Episode& episode() { return episode_; }
  const Episode& episode() const { return episode_; }

 private:
  NominalModel nominal_;
  std::unique_ptr<Controller> controller_;
  Episode episode_;
};

}  // namespace mmbench
