// MuJoCo's renderer off screen: draws a state of the model into an Image, with a text overlay.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "render/force_plot.h"
#include "render/image.h"
#include "render/offscreen_context.h"
#include "render/scene_setup.h"
#include "render/task_arrows.h"

namespace mmbench {

// Owns an OpenGL context and its own mjvScene, mjvOption, mjvCamera and mjrContext; every state
// it is given is copied before MuJoCo's visualiser sees it (that API takes mjData mutably), so
// the simulation it watches is only read. Visual settings: render/scene_setup.h.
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
  // Adds `arrow` to the picture.
  void AddArrow(const Arrow& arrow);
  // Adds the text `label` centred over `p_I` (m, world frame) of the picture, drawn after the
  // scene as the overlay is (MuJoCo's own labels in the scene come out as a black box per
  // glyph off screen); labels that would overlap are set side by side, left to right as their
  // points are, all inside the picture.
  void AddLabel(const std::array<double, 3>& p_I, const std::string& label);
  // Draws the picture into `out`, with the lines of `labels` and of `values` as two columns in
  // its top-left corner (none when both are empty), and `plot` in its top-right corner when
  // given (ForcePlotViewport) and the corner has room for it (kMinPlotWidth x kMinPlotHeight).
  // std::runtime_error on an OpenGL error.
  void Draw(const std::string& labels, const std::string& values, Image& out,
            ForcePlot* plot = nullptr);
  // Where the labels are drawn: each one's lower-left corner in pixels of the picture, as the
  // last Draw placed them.
  const std::vector<std::array<int, 2>>& label_corners() const { return label_corners_; }

  // the smallest corner a plot is drawn in (pixels): a smaller one garbles its text
  static constexpr int kMinPlotWidth = 240, kMinPlotHeight = 100;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  // sets label_corners_ for the labels and the camera of the scene
  void PlaceLabels();

  const mjModel* model_;
  int width_;
  int height_;
  OffscreenContext context_;
  ModelPtr visual_;                               // model_ with the renderer's visual settings
  std::unique_ptr<mjData, DataDeleter> scratch_;  // the copy of each state for the visualiser
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext gl_;
  struct Label {
    std::array<double, 3> p_I;
    std::string text;
  };
  std::vector<Label> labels_;                      // the picture's, since SetState
  std::vector<std::array<int, 2>> label_corners_;  // where the last Draw put them (pixels)
  std::vector<int> label_widths_;                  // their text's widths (pixels)
};

}  // namespace mmbench
