#include "render/frame_renderer.h"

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

void FrameRenderer::AddLabel(const std::array<double, 3>& p_I, const std::string& label) {
  mmbench::AddLabel(scene_, p_I, label);
}

void FrameRenderer::Draw(const std::string& labels, const std::string& values, Image& out) {
  context_.MakeCurrent();
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &gl_);
  if (!labels.empty() || !values.empty()) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels.c_str(), values.c_str(), &gl_);
  }
  out.Resize(width_, height_);
  mjr_readPixels(out.rgb.data(), nullptr, viewport, &gl_);
  CheckGlError("drawing a picture");
}

}  // namespace mmbench
