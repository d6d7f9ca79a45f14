// The frames of a run: an episode observer that draws the plant at a fixed frame rate and writes
// each frame as a PNG, numbered from frame_00000.png.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "render/frame_renderer.h"
#include "render/picture_model.h"
#include "scene/scene.h"
#include "sim/episode.h"

namespace mmbench {

// printf pattern of the frame files, as ffmpeg reads them too
inline constexpr const char* kFramePattern = "frame_%05d.png";

// When frames are taken: frame k at simulated time from + k / fps, for every such time < to.
struct FrameSchedule {
  double fps = 30.0;  // frames per simulated second (1/s)
  double from = 0.0;  // time of the first frame (s)
  double to = 1.0;    // end of the frames, exclusive (s)

  // Number of frames: ceil((to - from) fps), rounding errors aside.
  int Count() const;
  // Simulated time of frame k (s).
  double Time(int k) const { return from + k / fps; }
};

// The frames a FrameCapture takes, how they look, and where they go.
struct FrameCaptureSettings {
  FrameSchedule schedule;
  int width = 1280;        // pixels
  int height = 720;        // pixels
  CameraView view;         // what the frames look through
  std::string controller;  // controller id shown on each frame
  std::string directory;   // where the frames go (created)
};

// Takes frame k at the first physics step with d->time >= its time, with the overlay, the arrows
// (render/task_arrows.h) and the plot of the normal force over the last 10 s, which names the
// controller. Only reads the plant: each state is copied into the picture model, which is drawn.
class FrameCapture : public EpisodeObserver {
 public:
  // Frames of model `m` (its named elements in `index`), drawn with `picture` (of `m`); all
  // three must outlive this. Throws as FrameRenderer does, and
  // std::filesystem::filesystem_error when the directory cannot be made.
  FrameCapture(const mjModel* m, const SceneIndex& index, PictureModel& picture,
               FrameCaptureSettings settings);

  void OnStep(const mjData* d, const TaskReference& reference) override;

  const FrameCaptureSettings& settings() const { return settings_; }
  int frames_scheduled() const { return count_; }
  int frames_written() const { return next_; }
  // Wall-clock time spent drawing and writing frames (s).
  double draw_seconds() const { return draw_seconds_; }

 private:
  const mjModel* model_;
  const SceneIndex& index_;
  PictureModel& picture_;
  FrameCaptureSettings settings_;
  FrameRenderer renderer_;
  ForcePlot plot_;  // the forces of the last seconds, on every frame
  Image image_;
  int count_;
  int next_ = 0;      // the next frame to take
  double tolerance_;  // rounding of the simulation clock (s)
  double draw_seconds_ = 0.0;
};

}  // namespace mmbench
