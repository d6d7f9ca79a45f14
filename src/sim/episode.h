// The episode loop: physics at the scenario's time step with the wall contact applied at every
// step, the controller every control period with its torques held in between (zero-order hold),
// the base driven by its command, the recorder at its period, and divergence detection.
#pragma once

#include <string>

#include "controllers/controller.h"
#include "model/nominal_model.h"
#include "record/timeseries.h"
#include "scene/scene.h"
#include "sim/task_reference.h"

namespace mmbench {

// How a run ended: "ok", "diverged" at `time` for `reason`, or (set by the metrics' health
// checks) "degraded" for `reason`.
struct RunStatus {
  std::string state = "ok";
  double time = 0.0;
  std::string reason;
  bool ok() const { return state == "ok"; }
  bool diverged() const { return state == "diverged"; }
};

struct EpisodeResult {
  RunStatus status;
  long physics_steps = 0;
  long control_ticks = 0;
  double wall_seconds = 0.0;     // CPU wall-clock time of the loop
  double realtime_factor = 0.0;  // simulated seconds per wall-clock second
};

// Sees the plant after every physics step's position and velocity stages (time d->time), with
// the reference of the latest control tick. It must not change the simulation.
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void OnStep(const mjData* d, const TaskReference& reference) = 0;
};

// What a controller is configured against: the nominal model, the mount, the actuator limits,
// the start configuration, the control period and the tool's mass and sensor position.
ControllerContext MakeControllerContext(const Scene& scene, const NominalModel& nominal,
                                        const Scenario& scenario);

// Runs `scenario` on `scene` with `controller` (configured here against `nominal`); records
// into `record` and reports to `observer` when given. The reference is the scenario's task
// timeline unless `reference` is given.
EpisodeResult RunEpisode(const Scene& scene, const NominalModel& nominal, const Scenario& scenario,
                         Controller& controller, Timeseries* record,
                         EpisodeObserver* observer = nullptr,
                         const ReferenceSource* reference = nullptr);

}  // namespace mmbench
