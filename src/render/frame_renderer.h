// MuJoCo's renderer off screen: draws a state of the model into an Image, with a text overlay.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>

#include "render/image.h"
#include "render/offscreen_context.h"

namespace mmbench {

// What a picture looks through: one of the model's cameras, or MuJoCo's free camera.
struct CameraView {
  int camera = -1;                 // id of a camera of the model; -1: the free camera below
  std::array<double, 3> lookat{};  // free camera: the point it looks at, in {I} (m)
  double distance = 3.0;           // free camera: its distance from lookat (m)
  double azimuth = 90.0;           // free camera: heading of its view, from +x about +z (deg)
  double elevation = -15.0;        // free camera: pitch of its view, negative looks down (deg)
};

// Owns an OpenGL context and its own mjvScene, mjvOption, mjvCamera and mjrContext; every state
// it is given is copied before MuJoCo's visualiser sees it (that API takes mjData mutably), so
// the simulation it watches is only read. Shadows, reflections and multisampling are off: on
// llvmpipe together they slow frames about fivefold and add little to a picture of the task.
// The near clipping plane is 5 cm away, close enough for a close-up of the tool.
class FrameRenderer {
 public:
  // Renders `m` (which must outlive this) at width x height pixels, with room for `max_geoms`
  // geoms in the scene. The size must fit the model's off-screen buffer (<visual><global
  // offwidth offheight>): std::invalid_argument otherwise; std::runtime_error when OpenGL fails.
  FrameRenderer(const mjModel* m, int width, int height, int max_geoms = 1000);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Looks through `view` from the next SetState on. std::invalid_argument for a camera id
  // that the model does not have.
  void SetView(const CameraView& view);
  // Starts a picture of state `d`: its geoms, lights and the camera.
  void SetState(const mjData* d);
  // Adds the geoms of the tree of `root_body` (a child of the world body) at state `d`, drawn
  // with opacity `alpha` (0 to 1): a ghost of that tree at another instant.
  void AddGhost(const mjData* d, int root_body, float alpha);
  // Adds the text `label` at `p_I` (m, world frame) of the picture.
  void AddLabel(const std::array<double, 3>& p_I, const std::string& label);
  // Draws the picture into `out`, with the lines of `labels` and of `values` as two columns in
  // its top-left corner (none when both are empty). std::runtime_error on an OpenGL error.
  void Draw(const std::string& labels, const std::string& values, Image& out);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  // room for one more geom; std::runtime_error when the scene is full
  mjvGeom& NextGeom();

  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };

  static constexpr double kNear = 0.05;  // distance of the near clipping plane (m)

  const mjModel* model_;
  int width_;
  int height_;
  OffscreenContext context_;
  std::unique_ptr<mjModel, ModelDeleter> visual_;  // model_ with the renderer's visual settings
  std::unique_ptr<mjData, DataDeleter> scratch_;   // the copy of each state for the visualiser
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext gl_;
};

}  // namespace mmbench
