// What the viewer shows: the plant at a time, live from an episode (LivePlayback) or from a
// recorded time series (ReplayPlayback), with what the overlay, the arrows and the plot need.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "controllers/controller.h"

namespace mmbench {

class Playback {
 public:
  virtual ~Playback() = default;

  // The state shown: positions, velocities and sensors computed, time d->time.
  virtual const mjData* data() const = 0;
  // The reference of the control tick of that state (the desired force is its f(1)).
  virtual const TaskReference& reference() const = 0;
  // The wall's normal force on the tool at that state (N).
  virtual double wall_force() const = 0;

  // Shows the first state at or after simulated time `t` (s), or the last one there is. A live
  // episode only goes forward: an earlier `t` keeps the state shown.
  virtual void Seek(double t) = 0;
  // The time of one step: the physics step live, the record period in a replay (s).
  virtual double step() const = 0;
  // Whether the state shown is the last one (the run's end, or where it diverged).
  virtual bool AtEnd() const = 0;
  // Back to the first state.
  virtual void Restart() = 0;
  // Whether Seek can go back in time (a replay).
  virtual bool CanGoBack() const = 0;
  // One line on where the playback is, e.g. "live", "diverged at 3.2 s: ...", "row 12 of 700".
  virtual std::string Status() const = 0;
};

}  // namespace mmbench
