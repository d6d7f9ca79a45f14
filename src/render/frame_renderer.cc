#include "render/frame_renderer.h"

#include <cstdio>
#include <stdexcept>

namespace mmbench {
namespace {

// the overlay's font scale for a picture `height` pixels high (MuJoCo 2.2 has none below 100)
int FontScale(int height) {
  if (height >= 1400) return mjFONTSCALE_200;
  if (height >= 1000) return mjFONTSCALE_150;
  return mjFONTSCALE_100;
}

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

  // the renderer's visual settings, in its own copy of the shared model: no multisampling, and
  // the near clipping plane (MuJoCo's default is a fraction of the model's extent, which the
  // long floor and wall make 0.6 m)
  visual_.reset(mj_copyModel(nullptr, m));
  visual_->vis.quality.offsamples = 0;
  visual_->vis.map.znear = kNear / visual_->stat.extent;
  mjr_defaultContext(&gl_);
  mjr_makeContext(visual_.get(), &gl_, FontScale(height));
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_);
  if (gl_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&gl_);
    throw std::runtime_error("OpenGL: MuJoCo's off-screen framebuffer is not available");
  }

  // the abstract scene, without the costly effects; sites hidden
  mjv_defaultScene(&scene_);
  mjv_makeScene(visual_.get(), &scene_, max_geoms);
  scene_.flags[mjRND_SHADOW] = 0;
  scene_.flags[mjRND_REFLECTION] = 0;
  mjv_defaultOption(&option_);
  for (mjtByte& group : option_.sitegroup) group = 0;
  mjv_defaultCamera(&camera_);
  scratch_.reset(mj_makeData(m));
}

FrameRenderer::~FrameRenderer() {
  // the GL objects belong to this context; if it cannot be made current, OSMesa frees them
  try {
    context_.MakeCurrent();
    mjr_freeContext(&gl_);
  } catch (const std::runtime_error&) {
  }
  mjv_freeScene(&scene_);
}

void FrameRenderer::SetView(const CameraView& view) {
  if (view.camera < -1 || view.camera >= model_->ncam) {
    throw std::invalid_argument("camera id " + std::to_string(view.camera) + ": the model has " +
                                std::to_string(model_->ncam) + " cameras");
  }
  mjv_defaultCamera(&camera_);
  if (view.camera >= 0) {
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = view.camera;
    return;
  }
  camera_.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera_.lookat[i] = view.lookat[i];
  camera_.distance = view.distance;
  camera_.azimuth = view.azimuth;
  camera_.elevation = view.elevation;
}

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
  const mjtNum size[3] = {0.05, 0.05, 0.05};
  const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  mjvGeom& g = NextGeom();
  mjv_initGeom(&g, mjGEOM_LABEL, size, p_I.data(), nullptr, white);
  g.category = mjCAT_DECOR;
  std::snprintf(g.label, sizeof(g.label), "%s", label.c_str());
}

mjvGeom& FrameRenderer::NextGeom() {
  if (scene_.ngeom >= scene_.maxgeom) {
    throw std::runtime_error("the picture has more than " + std::to_string(scene_.maxgeom) +
                             " geoms");
  }
  return scene_.geoms[scene_.ngeom++];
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
  if (const int error = mjr_getError()) {
    char code[16];
    std::snprintf(code, sizeof(code), "0x%04x", error);
    throw std::runtime_error(std::string("OpenGL error ") + code + " while drawing a picture");
  }
}

}  // namespace mmbench
