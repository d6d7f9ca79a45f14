// The viewer's loop: a playback shown in a window, its clock run at a speed factor of real time
// (or, for a screenshot, a fixed simulated time per frame), driven by the keys of controls.h.
#pragma once

#include <string>

#include "scene/scene.h"
#include "view/playback.h"

namespace mmbench {

struct ViewerSettings {
  int width = 1280;        // of the window (pixels)
  int height = 720;        //
  int camera = -1;         // the first camera: -1 the free one, else the model's
  double speed = 1.0;      // simulated seconds per second
  std::string controller;  // its id, shown
  std::string title;       // of the window
  std::string scene_file;  // the scene's MJCF: its picture twin is drawn when there is one
  // headless test: after `frames` frames, each kScreenshotStep x speed simulated seconds on from
  // the one before, the window's picture is written to `screenshot` (PNG) and the viewer ends
  std::string screenshot;
  int frames = 0;
};

// simulated time between the frames of a screenshot run, at speed 1 (s)
inline constexpr double kScreenshotStep = 1.0 / 60.0;

// Shows `playback` of `scene` until the window is closed, Q or Esc, or SIGINT (or the screenshot
// is written). Prints the frame rate to stderr. Throws NoDisplay (view/window.h) without a
// display, std::runtime_error when OpenGL or the PNG fails.
void RunViewer(const Scene& scene, Playback& playback, const ViewerSettings& settings);

}  // namespace mmbench
