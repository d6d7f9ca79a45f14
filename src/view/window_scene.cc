#include "view/window_scene.h"

#include "render/task_arrows.h"

namespace mmbench {

WindowScene::WindowScene(const Scene& scene, const std::string& scene_path, int height, int camera)
    : scene_(scene),
      picture_(scene.model(), scene_path),
      visual_(VisualModel(picture_.model())),
      robot_(scene.model()->body_rootid[scene.index().body_arm_base]),
      camera_(camera) {
  mjr_defaultContext(&gl_);
  mjr_makeContext(visual_.get(), &gl_, FontScale(height));
  mjr_setBuffer(mjFB_WINDOW, &gl_);
  MakeAbstractScene(visual_.get(), 2000, scene3d_, option_);
  mjv_defaultCamera(&free_);
  if (camera_ >= 0) {  // the free camera is framed at the first state
    CameraView view;
    view.camera = camera_;
    SetCamera(scene.model(), view, view_);
  }
}

WindowScene::~WindowScene() {
  mjr_freeContext(&gl_);
  mjv_freeScene(&scene3d_);
}

void WindowScene::UseFree() {
  camera_ = -1;
  if (!framed_ && shown_) {
    // behind the robot and to its side, looking at it and the wall, 20 deg from above
    CameraView view;
    const mjtNum* p = shown_->xpos + 3 * robot_;
    view.lookat = {p[0], p[1], 0.8};
    view.distance = 3.2;
    view.azimuth = 60.0;
    view.elevation = -20.0;
    SetCamera(scene_.model(), view, free_);
    framed_ = true;
  }
  free_.type = tracking_ ? mjCAMERA_TRACKING : mjCAMERA_FREE;
  free_.trackbodyid = robot_;
  view_ = free_;
}

void WindowScene::NextCamera(int by) {
  const int n = scene_.model()->ncam + 1;  // the free camera first
  const int next = ((camera_ + 1 + by) % n + n) % n - 1;
  if (next < 0) {
    UseFree();
    return;
  }
  if (camera_ < 0) free_ = view_;
  camera_ = next;
  CameraView view;
  view.camera = next;
  SetCamera(scene_.model(), view, view_);
}

std::string WindowScene::CameraName() const {
  if (camera_ >= 0) return mj_id2name(scene_.model(), mjOBJ_CAMERA, camera_);
  return tracking_ ? "free, following the robot" : "free";
}

void WindowScene::ToggleTracking() {
  tracking_ = !tracking_;
  if (camera_ < 0) free_ = view_;
  UseFree();
}

void WindowScene::MoveCamera(int action, double dx, double dy) {
  if (camera_ >= 0) UseFree();
  mjv_moveCamera(visual_.get(), action, dx, dy, &scene3d_, &view_);
}

void WindowScene::SetState(const mjData* d, double wall_force) {
  mjData* shown = picture_.Sync(d);
  shown_ = shown;
  if (camera_ < 0 && !framed_) UseFree();
  mjv_updateScene(visual_.get(), shown, &option_, nullptr, &view_, mjCAT_ALL, &scene3d_);

  // the wall's force on the tool and the base's velocity, beside the bodies
  for (const Arrow& a : TaskArrows(scene_.model(), scene_.index(), d, wall_force)) {
    AddArrow(scene3d_, a.from, a.to, a.width, a.rgba);
  }
}

void WindowScene::Render(const mjrRect& viewport) { mjr_render(viewport, &scene3d_, &gl_); }

void WindowScene::ReadPixels(const mjrRect& viewport, Image& out) {
  out.Resize(viewport.width, viewport.height);
  mjr_readPixels(out.rgb.data(), nullptr, viewport, &gl_);
  CheckGlError("reading the window");
}

}  // namespace mmbench
