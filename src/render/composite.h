// The robot at several instants in one picture, like the paper's Fig. 1(a): the state at each
// instant is kept during the run; the picture shows the last instant solid and the earlier ones
// as ghosts in the same scene, fainter the earlier they are, each labelled with its time. Ghosts
// keep the instants where they happened along the wall, which a row of separate pictures loses.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

#include "render/frame_renderer.h"
#include "render/picture_model.h"
#include "scene/scene.h"
#include "sim/episode.h"

namespace mmbench {

// `count` (>= 1) instants of a composite from `from` to `to` (s, from < to): evenly spaced,
// each a multiple of a round step (1, 2 or 5 times a power of ten, at least a tenth of the even
// spacing), the first at or after `from`, the last at or before `to`, the spacing a multiple of
// that step at most two steps short of the even one: 28, 28.6, 29.2, 29.8 over 28 to 29.999 s. One
// instant, or an empty span, gives `to` alone.
std::vector<double> CompositeInstants(double from, double to, int count);

// An episode observer that keeps the plant at chosen instants, then draws them in one picture.
class CompositeCapture : public EpisodeObserver {
 public:
  // Instants `times` (s; sorted here) of model `m` (its named elements in `index`), drawn with
  // `picture` (of `m`); all three must outlive this. Each is taken at the first physics step
  // with d->time >= it.
  CompositeCapture(const mjModel* m, const SceneIndex& index, PictureModel& picture,
                   std::vector<double> times);

  void OnStep(const mjData* d, const TaskReference& reference) override;

  const std::vector<double>& times() const { return times_; }
  // Number of instants reached so far (a diverged run stops early).
  int instants_taken() const { return static_cast<int>(states_.size()); }

  // Draws the instants taken (at least one; std::logic_error otherwise) at width x height
  // pixels, through a free camera that frames the robot at every instant, looking at the wall
  // from behind the robot (a camera that tracks the robot would show the last instant only).
  // Throws as FrameRenderer does.
  void Draw(int width, int height, Image& out) const;

 private:
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };

  // the view: at the wall from behind the robot, turned a little along +x, 20 deg from above
  static constexpr double kAzimuth = 70.0;     // deg
  static constexpr double kElevation = -20.0;  // deg
  static constexpr double kLabelAbove = 0.25;  // height of the time labels over the robot (m)

  // the height of the robot's highest point at state `d` (m)
  double Top(const mjData* d) const;
  // the view that fits the robot and its labels at every instant taken into width x height
  CameraView FramingView(int width, int height) const;

  const mjModel* model_;
  PictureModel* picture_;
  int robot_;  // the robot's root body, the same in the picture model
  std::vector<double> times_;
  std::vector<std::unique_ptr<mjData, DataDeleter>> states_;  // a copy per instant taken
  double tolerance_;                                          // rounding of the clock (s)
};

}  // namespace mmbench
