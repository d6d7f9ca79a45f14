#include "render/scene_setup.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mmbench {

ModelPtr VisualModel(const mjModel* m) {
  ModelPtr visual(mj_copyModel(nullptr, m));
  visual->vis.quality.offsamples = 0;
  visual->vis.map.znear = kNearPlane / visual->stat.extent;
  return visual;
}

void MakeAbstractScene(const mjModel* visual, int max_geoms, mjvScene& scene, mjvOption& option) {
  mjv_defaultScene(&scene);
  mjv_makeScene(visual, &scene, max_geoms);
  scene.flags[mjRND_SHADOW] = 0;
  scene.flags[mjRND_REFLECTION] = 0;
  mjv_defaultOption(&option);
  for (mjtByte& group : option.sitegroup) group = 0;
}

void SetCamera(const mjModel* m, const CameraView& view, mjvCamera& camera) {
  if (view.camera < -1 || view.camera >= m->ncam) {
    throw std::invalid_argument("camera id " + std::to_string(view.camera) + ": the model has " +
                                std::to_string(m->ncam) + " cameras");
  }
  mjv_defaultCamera(&camera);
  if (view.camera >= 0) {
    camera.type = mjCAMERA_FIXED;
    camera.fixedcamid = view.camera;
    return;
  }
  camera.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera.lookat[i] = view.lookat[i];
  camera.distance = view.distance;
  camera.azimuth = view.azimuth;
  camera.elevation = view.elevation;
}

int FontScale(int height) {
  if (height >= 1400) return mjFONTSCALE_200;
  if (height >= 1000) return mjFONTSCALE_150;
  return mjFONTSCALE_100;
}

mjvGeom& NextGeom(mjvScene& scene) {
  if (scene.ngeom >= scene.maxgeom) {
    throw std::runtime_error("the picture has more than " + std::to_string(scene.maxgeom) +
                             " geoms");
  }
  return scene.geoms[scene.ngeom++];
}

void AddArrow(mjvScene& scene, const std::array<double, 3>& from, const std::array<double, 3>& to,
              double width, const std::array<float, 4>& rgba) {
  const double length = std::hypot(to[0] - from[0], to[1] - from[1], to[2] - from[2]);
  if (length < 1e-3) return;
  mjvGeom& g = NextGeom(scene);
  mjv_initGeom(&g, mjGEOM_ARROW, nullptr, nullptr, nullptr, rgba.data());
  mjv_makeConnector(&g, mjGEOM_ARROW, width, from[0], from[1], from[2], to[0], to[1], to[2]);
  g.category = mjCAT_DECOR;
}

void CheckGlError(const std::string& doing) {
  if (const int error = mjr_getError()) {
    char code[16];
    std::snprintf(code, sizeof(code), "0x%04x", error);
    throw std::runtime_error(std::string("OpenGL error ") + code + " while " + doing);
  }
}

}  // namespace mmbench
