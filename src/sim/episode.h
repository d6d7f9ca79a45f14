// The episode loop: physics at the scenario's time step with the wall contact applied at every
// step, the controller every control period with its torques held in between (zero-order hold),
// the base driven by its command, the recorder at its period, and divergence detection.
#pragma once

#include <memory>
#include <string>

#include "controllers/controller.h"
#include "model/nominal_model.h"
#include "record/timeseries.h"
#include "scene/scene.h"
#include "sim/task_reference.h"
#include "sim/wall_contact.h"

namespace mmbench {

// How a run ended: "ok", "diverged" at `time` for `reason`, "failed" at `time` when the controller
// reported a failure (Controller::Failure, its text the reason) or the run's wall-clock limit
// passed (sim/time_limit.h; `time_limit` that limit), or (set by the metrics' health checks)
// "degraded" for `reason`. A diverged or failed run stopped early and is never scored.
struct RunStatus {
  std::string state = "ok";
  double time = 0.0;
  std::string reason;
  double time_limit = 0.0;  // the wall-clock limit (s) that stopped the run, else 0
  bool ok() const { return state == "ok"; }
  bool diverged() const { return state == "diverged"; }
  bool failed() const { return state == "failed"; }
  bool stopped() const { return diverged() || failed(); }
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

// One episode, stepped by its caller: RunEpisode steps it to the end; the viewer steps it live.
// Builds the initial state and configures and resets `controller` against `nominal`; all the
// arguments must outlive it. Records into `record` and reports to `observer` when given. The
// reference is the scenario's task timeline unless `reference` is given.
class Episode {
 public:
  Episode(const Scene& scene, const NominalModel& nominal, const Scenario& scenario,
          Controller& controller, Timeseries* record, EpisodeObserver* observer = nullptr,
          const ReferenceSource* reference = nullptr);
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  // One physics step (with its control tick, base command and record row when due); false,
  // doing nothing, once the episode is over (its duration reached, diverged or failed).
  bool Step();
  bool done() const;

  // The same steps for a caller that gives the torques itself (the Python environment, whose
  // actions are joint torques): StepToControl() steps to the next control tick and stops inside
  // it, once measured (measured() and reference() are what a controller would get); false once
  // the episode is over. Act(tau) then finishes that step with `tau` as the controller's
  // torques, held to the next tick. The episode's controller is configured and reset, never
  // updated.
  bool StepToControl();
  void Act(const Eigen::VectorXd& tau);
  const MeasuredState& measured() const;

  // The plant after the last step (d->time its time), the wall contact and the reference of the
  // latest step and control tick.
  const mjData* data() const;
  const WallContactState& wall() const;
  const TaskReference& reference() const;
  // The status and counters so far (wall_seconds and realtime_factor: RunEpisode's).
  const EpisodeResult& result() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Runs `scenario` on `scene` with `controller` (configured here against `nominal`) to its end;
// records into `record` and reports to `observer` when given. The reference is the scenario's
// task timeline unless `reference` is given.
EpisodeResult RunEpisode(const Scene& scene, const NominalModel& nominal, const Scenario& scenario,
                         Controller& controller, Timeseries* record,
                         EpisodeObserver* observer = nullptr,
                         const ReferenceSource* reference = nullptr);

}  // namespace mmbench
