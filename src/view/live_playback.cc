#include "view/live_playback.h"

#include <cstdio>

namespace mmbench {

LivePlayback::LivePlayback(const Scene& scene, const Scenario& scenario)
    : scene_(scene),
      scenario_(scenario),
      shown_(mj_makeData(scene.model())),
      tolerance_(1e-6 * scene.model()->opt.timestep) {
  Restart();
}

LivePlayback::~LivePlayback() {
  run_.reset();
  mj_deleteData(shown_);
}

void LivePlayback::Restart() {
  run_.reset();
  EpisodeObserver* observer = this;
  run_ = std::make_unique<ScenarioEpisode>(scene_, scenario_, nullptr, observer);
  target_ = 0.0;
  reached_ = false;
  Seek(0.0);
}

void LivePlayback::Seek(double t) {
  if (t < target_) return;
  target_ = t;
  reached_ = false;
  while (!reached_ && run_->episode().Step()) {
  }
}

bool LivePlayback::AtEnd() const { return run_->episode().done(); }

void LivePlayback::OnStep(const mjData* d, const TaskReference& reference) {
  if (d->time < target_ - tolerance_) return;
  mj_copyData(shown_, scene_.model(), d);
  reference_ = reference;
  wall_force_ = run_->episode().wall().normal_force;
  reached_ = true;
}

std::string LivePlayback::Status() const {
  const RunStatus& status = run_->episode().result().status;
  if (status.diverged()) {
    char text[64];
    std::snprintf(text, sizeof(text), "diverged at %.3f s: ", status.time);
    return text + status.reason;
  }
  return AtEnd() ? "live, at the end" : "live";
}

}  // namespace mmbench
