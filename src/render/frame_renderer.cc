#include "render/frame_renderer.h"

#include <GL/gl.h>

#include <cmath>
#include <mutex>
#include <stdexcept>

namespace mmbench {
namespace {

// MuJoCo loads its GL functions process-wide as a context is made: renderers on several threads
// (an ablation's runs) make and free theirs one at a time
std::mutex gl_setup;

}  // namespace

FrameRenderer::FrameRenderer(const mjModel* m, int width, int height, int max_geoms)
    : model_(m), width_(width), height_(height) {
  // the picture must fit MuJoCo's off-screen buffer
  const int max_width = m->vis.global.offwidth, max_height = m->vis.global.offheight;
  if (width < 1 || height < 1 || width > max_width || height > max_height) {
    throw std::invalid_argument("picture size " + std::to_string(width) + "x" +
                                std::to_string(height) + " outside the off-screen buffer 1x1 to " +
                                std::to_string(max_width) + "x" + std::to_string(max_height));
  }

  // the renderer's visual settings, in its own copy of the shared model
  visual_ = VisualModel(m);
  const std::lock_guard<std::mutex> lock(gl_setup);
  mjr_defaultContext(&gl_);
  mjr_makeContext(visual_.get(), &gl_, FontScale(height));
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
  if (gl_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&gl_);
    throw std::runtime_error("OpenGL: MuJoCo's off-screen framebuffer is not available");
  }

  MakeAbstractScene(visual_.get(), max_geoms, scene_, option_);
  mjv_defaultCamera(&camera_);
  scratch_.reset(mj_makeData(m));
}

FrameRenderer::~FrameRenderer() {
  // the GL objects belong to this context; if it cannot be made current, OSMesa frees them
  try {
    const std::lock_guard<std::mutex> lock(gl_setup);
    context_.MakeCurrent();
    mjr_freeContext(&gl_);
  } catch (const std::runtime_error&) {
  }
  mjv_freeScene(&scene_);
}

void FrameRenderer::SetView(const CameraView& view) { SetCamera(model_, view, camera_); }

void FrameRenderer::SetState(const mjData* d) {
  labels_.clear();
  mj_copyData(scratch_.get(), model_, d);
  mjv_updateScene(visual_.get(), scratch_.get(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
}

void FrameRenderer::AddGhost(const mjData* d, int root_body, float alpha) {
  // every moving geom at that state, appended to the scene
  mj_copyData(scratch_.get(), model_, d);
  const int overflows = scratch_->warning[mjWARN_VGEOMFULL].number;
  const int first = scene_.ngeom;
  mjv_addGeoms(visual_.get(), scratch_.get(), &option_, nullptr, mjCAT_DYNAMIC, &scene_);
  if (scratch_->warning[mjWARN_VGEOMFULL].number > overflows) {
    throw std::runtime_error("the picture has more than " + std::to_string(scene_.maxgeom) +
                             " geoms");
  }

  // keep those of the tree, faded
  int kept = first;
  for (int i = first; i < scene_.ngeom; ++i) {
    mjvGeom& g = scene_.geoms[i];
    if (g.objtype != mjOBJ_GEOM || model_->body_rootid[model_->geom_bodyid[g.objid]] != root_body) {
      continue;
    }
    g.rgba[3] *= alpha;
    g.transparent = alpha < 1.0f;
    scene_.geoms[kept++] = g;
  }
  scene_.ngeom = kept;
}

void FrameRenderer::AddArrow(const Arrow& arrow) {
  mmbench::AddArrow(scene_, arrow.from, arrow.to, arrow.width, arrow.rgba);
}

void FrameRenderer::AddLabel(const std::array<double, 3>& p_I, const std::string& label) {
  labels_.push_back({p_I, label});
}

void FrameRenderer::PlaceLabels() {
  // the camera's frame and frustum, as mjr_render projects
  const mjvGLCamera cam = mjv_averageCamera(scene_.camera, scene_.camera + 1);
  const float* f = cam.forward;
  const float* u = cam.up;
  const float right[3] = {f[1] * u[2] - f[2] * u[1], f[2] * u[0] - f[0] * u[2],
                          f[0] * u[1] - f[1] * u[0]};
  const double height = cam.frustum_top - cam.frustum_bottom;
  const double half_width = 0.5 * height * width_ / height_;

  // each label centred over its point
  const int n = static_cast<int>(labels_.size());
  label_corners_.assign(n, {0, 0});
  label_widths_.assign(n, 0);
  std::vector<double> centre(n);
  for (int k = 0; k < n; ++k) {
    double ahead = 0.0, across = 0.0, above = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double v = labels_[k].p_I[i] - cam.pos[i];
      ahead += v * f[i];
      across += v * right[i];
      above += v * u[i];
    }
    for (const unsigned char c : labels_[k].text) label_widths_[k] += gl_.charWidth[c];
    centre[k] = (cam.frustum_near * across / ahead - cam.frustum_center + half_width) /
                (2.0 * half_width) * width_;
    const double y = (cam.frustum_near * above / ahead - cam.frustum_bottom) / height * height_;
    label_corners_[k] = {static_cast<int>(std::lround(centre[k] - 0.5 * label_widths_[k])),
                         static_cast<int>(std::lround(y))};
  }

  // left to right, a label that would overlap the one before (their boxes with margins, at
  // heights less than a line apart) moved right of it; then, from the right, back inside the
  // picture, each pushing the one before it
  const int margin = gl_.charHeight / 4, line = gl_.charHeight + 2 * margin;
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return centre[a] < centre[b]; });
  const auto level = [&](int a, int b) {  // whether a and b are within a line in height
    return std::abs(label_corners_[a][1] - label_corners_[b][1]) < line + 2;
  };
  const auto right_of = [&](int a) { return label_corners_[a][0] + label_widths_[a] + 2 * margin; };
  for (int i = 1; i < n; ++i) {
    const int a = order[i - 1], b = order[i];
    if (level(a, b)) label_corners_[b][0] = std::max(label_corners_[b][0], right_of(a) + 2);
  }
  for (int i = n - 1; i >= 0; --i) {
    const int b = order[i];
    int limit = width_ - margin - label_widths_[b];
    if (i + 1 < n && level(b, order[i + 1])) {
      limit = std::min(limit, label_corners_[order[i + 1]][0] - 2 - 2 * margin - label_widths_[b]);
    }
    label_corners_[b][0] = std::max(margin, std::min(label_corners_[b][0], limit));
  }
}

void FrameRenderer::Draw(const std::string& labels, const std::string& values, Image& out,
                         ForcePlot* plot) {
  context_.MakeCurrent();
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &gl_);
  PlaceLabels();
  // each label as the overlay's text: white on a dark box (MuJoCo's shadow font, which its
  // labels in the scene use, draws a black box per glyph here); the boxes first, each setting
  // the viewport to itself, then the text in the whole picture
  const int margin = gl_.charHeight / 4;  // as PlaceLabels' line
  for (size_t i = 0; i < labels_.size(); ++i) {
    const auto& [left, bottom] = label_corners_[i];
    mjr_rectangle({left - margin, bottom - margin, label_widths_[i] + 2 * margin,
                   gl_.charHeight + 2 * margin},
                  0.2f, 0.2f, 0.2f, 0.7f);
  }
  glViewport(0, 0, width_, height_);
  for (size_t i = 0; i < labels_.size(); ++i) {
    const auto& [left, bottom] = label_corners_[i];
    mjr_text(mjFONT_NORMAL, labels_[i].text.c_str(), &gl_, static_cast<float>(left) / width_,
             static_cast<float>(bottom) / height_, 1.0f, 1.0f, 1.0f);
  }
  if (!labels.empty() || !values.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels.c_str(), values.c_str(), &gl_);
  }
  const mjrRect corner = ForcePlotViewport(width_, height_, true);
  if (plot && corner.width >= kMinPlotWidth && corner.height >= kMinPlotHeight) {
    plot->Draw(corner, gl_);
  }
  out.Resize(width_, height_);
  mjr_readPixels(out.rgb.data(), nullptr, viewport, &gl_);
  CheckGlError("drawing a picture");
}

}  // namespace mmbench
