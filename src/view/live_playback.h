// An episode run live, stepped by the viewer through the same loop as mmbench run.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

#include "scene/scene.h"
#include "sim/episode.h"
#include "sim/run_scenario.h"
#include "view/playback.h"

namespace mmbench {

// Shows the state that an episode observer sees (after the position and velocity stages of a
// physics step), the same that mmbench render draws.
class LivePlayback : public Playback, private EpisodeObserver {
 public:
  // The episode of `scenario` on `scene` (both must outlive this), at its first state.
  LivePlayback(const Scene& scene, const Scenario& scenario);
  ~LivePlayback() override;

  const mjData* data() const override { return shown_; }
  const TaskReference& reference() const override { return reference_; }
  double wall_force() const override { return wall_force_; }
  void Seek(double t) override;
  double step() const override { return scene_.model()->opt.timestep; }
  bool AtEnd() const override;
  void Restart() override;
  bool CanGoBack() const override { return false; }
  std::string Status() const override;

 private:
  void OnStep(const mjData* d, const TaskReference& reference) override;

  const Scene& scene_;
  const Scenario& scenario_;
  std::unique_ptr<ScenarioEpisode> run_;
  mjData* shown_;
  TaskReference reference_;
  double wall_force_ = 0.0;
  double target_ = 0.0;   // the time to show
  bool reached_ = false;  // whether a step at or after target_ was shown
  double tolerance_;      // rounding of the clock (s)
};

}  // namespace mmbench
