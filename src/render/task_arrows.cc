#include "render/task_arrows.h"

#include <algorithm>
#include <cmath>

namespace mmbench {
namespace {

constexpr std::array<float, 4> kForceColour{1.0f, 0.2f, 0.1f, 1.0f};
constexpr std::array<float, 4> kVelocityColour{0.2f, 0.85f, 0.3f, 1.0f};

// how far geom `g` reaches from its centre along unit vector `u` (m): exact for a box, its
// bounding sphere otherwise
double Reach(const mjModel* m, const mjData* d, int g, const std::array<double, 3>& u) {
  if (m->geom_type[g] != mjGEOM_BOX) return m->geom_rbound[g];
  const mjtNum* R = d->geom_xmat + 9 * g;  // columns: the box's axes in {I}
  double reach = 0.0;
  for (int i = 0; i < 3; ++i) {
    reach += std::abs(u[0] * R[i] + u[1] * R[3 + i] + u[2] * R[6 + i]) * m->geom_size[3 * g + i];
  }
  return reach;
}

// how far the base body's geoms reach from `origin` along `u` (m)
double BaseReach(const mjModel* m, const SceneIndex& index, const mjData* d,
                 const std::array<double, 3>& origin, const std::array<double, 3>& u) {
  double reach = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != index.body_base) continue;
    double along = 0.0;
    for (int i = 0; i < 3; ++i) along += (d->geom_xpos[3 * g + i] - origin[i]) * u[i];
    reach = std::max(reach, along + Reach(m, d, g, u));
  }
  return reach;
}

}  // namespace

std::vector<Arrow> TaskArrows(const mjModel* m, const SceneIndex& index, const mjData* d,
                              double wall_force) {
  std::vector<Arrow> arrows;

  // the wall's force on the tool, from the wall face towards the robot, over the tool's sphere
  const mjtNum* c = d->geom_xpos + 3 * index.geom_tool;
  const double face_y = d->geom_xpos[3 * index.geom_wall + 1];
  const double z = c[2] + m->geom_size[3 * index.geom_tool] + kArrowGap;
  arrows.push_back(
      {{c[0], face_y, z}, {c[0], face_y - kForceArrowScale * wall_force, z}, 0.012, kForceColour});

  // the base's velocity, from beyond its edge that way, level with its top
  const double vx = d->qvel[index.base_dof[0]], vy = d->qvel[index.base_dof[1]];
  const double speed = std::hypot(vx, vy);
  if (speed > 0.0) {
    const mjtNum* b = d->xpos + 3 * index.body_base;
    const std::array<double, 3> centre{b[0], b[1], b[2]};
    const std::array<double, 3> u{vx / speed, vy / speed, 0.0};
    const double out = BaseReach(m, index, d, centre, u) + kArrowGap;
    const double top = b[2] + BaseReach(m, index, d, centre, {0.0, 0.0, 1.0});
    const std::array<double, 3> from{b[0] + out * u[0], b[1] + out * u[1], top};
    arrows.push_back({from,
                      {from[0] + kVelocityArrowScale * vx, from[1] + kVelocityArrowScale * vy, top},
                      0.02,
                      kVelocityColour});
  }
  return arrows;
}

ArrowLegend TaskArrowLegend() {
  static_assert(kForceArrowScale == 0.02 && kVelocityArrowScale == 1.0, "the legend's scales");
  return {"wall force arrow (red)\nbase velocity arrow (green)", "2 cm per N\n1 m per m/s"};
}

}  // namespace mmbench
