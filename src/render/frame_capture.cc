#include "render/frame_capture.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "render/overlay.h"
#include "render/png_writer.h"
#include "render/task_arrows.h"

namespace mmbench {

namespace fs = std::filesystem;

int FrameSchedule::Count() const {
  // the k with from + k / fps < to; a product a hair above a whole number is that number
  const double frames = (to - from) * fps;
  return frames > 0.0 ? static_cast<int>(std::ceil(frames - 1e-9)) : 0;
}

FrameCapture::FrameCapture(const mjModel* m, const SceneIndex& index, PictureModel& picture,
                           FrameCaptureSettings settings)
    : model_(m),
      index_(index),
      picture_(picture),
      settings_(std::move(settings)),
      renderer_(picture.model(), settings_.width, settings_.height),
      plot_(settings_.controller),
      count_(settings_.schedule.Count()),
      tolerance_(1e-6 * m->opt.timestep) {
  renderer_.SetView(settings_.view);
  fs::create_directories(settings_.directory);
}

void FrameCapture::OnStep(const mjData* d, const TaskReference& reference) {
  // the forces of every step up to the last frame, for the plot
  const FrameSchedule& schedule = settings_.schedule;
  if (next_ >= count_) return;
  const double measured = MeasuredNormalForce(model_, index_, d);
  plot_.Add(d->time, reference.f(1), measured);

  // the first step at or after the next frame's time
  if (d->time < schedule.Time(next_) - tolerance_) return;
  const auto start = std::chrono::steady_clock::now();

  // draw the state with its overlay, arrows and plot
  const OverlayText text = FrameOverlay(model_, index_, d, reference, settings_.controller);
  renderer_.SetState(picture_.Sync(d));
  for (const Arrow& arrow : TaskArrows(model_, index_, d, measured)) renderer_.AddArrow(arrow);
  renderer_.Draw(text.labels, text.values, image_, &plot_);

  // one file for every frame whose time this step reached
  char name[32];
  while (next_ < count_ && d->time >= schedule.Time(next_) - tolerance_) {
    std::snprintf(name, sizeof(name), kFramePattern, next_);
    WritePng((fs::path(settings_.directory) / name).string(), image_);
    ++next_;
  }
  draw_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace mmbench
