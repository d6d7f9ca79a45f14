// What every picture of the scene shares, off screen (FrameRenderer) and in the viewer's window:
// the model's copy with the renderer's visual settings, the abstract scene without the costly
// effects, the camera of a CameraView, the font scale, and arrows added to a scene.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>

namespace mmbench {

// What a picture looks through: one of the model's cameras, or MuJoCo's free camera.
struct CameraView {
  int camera = -1;                 // id of a camera of the model; -1: the free camera below
  std::array<double, 3> lookat{};  // free camera: the point it looks at, in {I} (m)
  double distance = 3.0;           // free camera: its distance from lookat (m)
  double azimuth = 90.0;           // free camera: heading of its view, from +x about +z (deg)
  double elevation = -15.0;        // free camera: pitch of its view, negative looks down (deg)
};

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;

// distance of the near clipping plane (m): close enough for a close-up of the tool
inline constexpr double kNearPlane = 0.05;

// A copy of `m` with the renderer's visual settings: no multisampling off screen, and the near
// clipping plane kNearPlane away (MuJoCo's default is a fraction of the model's extent, which
// the long floor and wall make 0.6 m).
ModelPtr VisualModel(const mjModel* m);

// Makes `scene` (room for `max_geoms` geoms) and `option` for `visual`: shadows and reflections
// off (on llvmpipe together with multisampling they slow frames about fivefold and add little
// to a picture of the task), sites hidden.
void MakeAbstractScene(const mjModel* visual, int max_geoms, mjvScene& scene, mjvOption& option);

// Sets `camera` to look through `view`. std::invalid_argument for a camera id that `m` does not
// have.
void SetCamera(const mjModel* m, const CameraView& view, mjvCamera& camera);

// The overlay's font scale for a picture `height` pixels high (MuJoCo 2.2 has none below 100).
int FontScale(int height);

// Room for one more geom in `scene`; std::runtime_error when it is full.
mjvGeom& NextGeom(mjvScene& scene);

// Adds an arrow from `from` to `to` (m, world frame), `width` thick (m), coloured `rgba`; none
// when it is shorter than a millimetre.
void AddArrow(mjvScene& scene, const std::array<double, 3>& from, const std::array<double, 3>& to,
              double width, const std::array<float, 4>& rgba);

// Throws std::runtime_error naming OpenGL's error and what was being done (`doing`), if any.
void CheckGlError(const std::string& doing);

}  // namespace mmbench
