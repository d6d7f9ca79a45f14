// The plot of the desired and measured normal force over the last seconds (mjr_figure), titled
// with the controller: in the viewer's window and on every rendered frame.
#pragma once

#include <mujoco/mujoco.h>

#include <deque>
#include <memory>
#include <string>

#include "render/nice_axis.h"

namespace mmbench {

// Where the plot goes in a picture `width` x `height` pixels: its bottom-right corner (the
// viewer's, whose top right holds the playback's state), or its top-right corner with `top`
// (rendered frames, whose scene cameras show the base in the lower half), half its width and a
// third of its height at most.
mjrRect ForcePlotViewport(int width, int height, bool top = false);

class ForcePlot {
 public:
  // A plot of the last `window` seconds of a run of `controller` (its id, in the title).
  explicit ForcePlot(const std::string& controller, double window = 10.0);

  // Adds the forces at time `t` (s, N); a time before the last one's drops the later samples
  // (a restart or a step back in a replay).
  void Add(double t, double desired, double measured);
  // Draws into `viewport` of the current GL context, with a force tick every 60 pixels of its
  // height at most (2 to 5 intervals).
  void Draw(const mjrRect& viewport, const mjrContext& gl);

 private:
  // axis `which` (0: time, 1: force) of the figure over `axis`, its ticks at every step
  void SetAxis(const NiceAxis& axis, int which);
  struct Sample {
    double t, desired, measured;
  };
  double window_;
  std::deque<Sample> samples_;
  std::unique_ptr<mjvFigure> figure_;  // large (two lines of 1000 points each among its 100)
};

}  // namespace mmbench
