// The picture in the viewer's window: MuJoCo's abstract scene, camera and rendering context on
// the window's GL context, with the arrows of the wall force and the base's velocity.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "render/image.h"
#include "render/picture_model.h"
#include "render/scene_setup.h"
#include "scene/scene.h"

namespace mmbench {

class WindowScene {
 public:
  // Draws `scene` (which must outlive this), loaded from `scene_path`, in the current GL
  // context: its picture twin when it has one (render/picture_model.h). For a window `height`
  // pixels high (the font's size). Starts through camera `camera`: -1 the free camera, else one
  // of the model's.
  WindowScene(const Scene& scene, const std::string& scene_path, int height, int camera);
  ~WindowScene();
  WindowScene(const WindowScene&) = delete;
  WindowScene& operator=(const WindowScene&) = delete;

  // Cameras in turn: the free camera, then the model's; `by` +1 the next, -1 the previous.
  void NextCamera(int by);
  // The camera's name ("free", "free, following the robot", or the model's).
  std::string CameraName() const;
  // Whether the free camera follows the robot; toggled here (and the free camera taken).
  void ToggleTracking();
  // Mouse input on the free camera (taken when another is in use): mjv_moveCamera's `action`
  // by dx, dy (fractions of the window's height).
  void MoveCamera(int action, double dx, double dy);

  // Starts a picture of state `d` with the arrows (render/task_arrows.h): the wall's normal
  // force `wall_force` (N) on the tool, and the base's velocity.
  void SetState(const mjData* d, double wall_force);
  // Renders it into `viewport` of the window.
  void Render(const mjrRect& viewport);
  const mjrContext& gl() const { return gl_; }
  // The window's picture as drawn so far (its back buffer) into `out`.
  void ReadPixels(const mjrRect& viewport, Image& out);

 private:
  void UseFree();  // the free camera, framing the robot the first time

  const Scene& scene_;
  PictureModel picture_;
  ModelPtr visual_;
  const mjData* shown_ = nullptr;  // the picture's state (picture_'s), once set
  int robot_;                      // the robot's root body
  int camera_;                     // -1 free, else the model's
  bool tracking_ = true;           // the free camera follows the robot
  bool framed_ = false;            // the free camera was set up
  mjvScene scene3d_;
  mjvOption option_;
  mjvCamera view_;
  mjvCamera free_;
  mjrContext gl_;
};

}  // namespace mmbench
