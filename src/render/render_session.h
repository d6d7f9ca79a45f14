// Everything one run renders: its frames during the run; then the video of them and the
// composite picture, all into the run's output directory.
#pragma once

#include <mujoco/mujoco.h>

#include <optional>
#include <string>
#include <vector>

#include "render/composite.h"
#include "render/frame_capture.h"
#include "render/picture_model.h"
#include "scene/scene.h"
#include "sim/episode.h"

namespace mmbench {

// What a run renders, already validated (src/cli/render_options.h does it for the command
// line).
struct RenderSettings {
  FrameCaptureSettings frames;    // its directory is set by the session
  std::vector<double> composite;  // instants of composite.png (s); empty: no composite
};

// Writes DIR/frames/frame_00000.png ... during the run, and DIR/video.mp4 (when ffmpeg is on the
// PATH) and DIR/composite.png at Finish().
class RenderSession : public EpisodeObserver {
 public:
  // Renders model `m` (its named elements in `index`), loaded from `scene_path`, into the folder
  // `dir`; `m` and `index` must outlive this. Draws the scene's picture twin when it has one
  // (PictureModel). Throws as PictureModel and FrameCapture do.
  RenderSession(const mjModel* m, const SceneIndex& index, const std::string& scene_path,
                RenderSettings settings, std::string dir);

  // What the pictures are drawn with.
  const PictureModel& picture() const { return picture_; }

  void OnStep(const mjData* d, const TaskReference& reference) override;

  // After the run: makes the video and the composite of what the run reached. Returns a line
  // for each output, saying what was made or why not. Throws std::runtime_error when ffmpeg or
  // a PNG write fails.
  std::string Finish();

 private:
  const mjModel* model_;
  std::string dir_;
  PictureModel picture_;
  FrameCapture frames_;
  std::optional<CompositeCapture> composite_;
};

}  // namespace mmbench
