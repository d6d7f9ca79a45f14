#include "robot_import/hand_reach.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace mmbench {

double ReachAlongZ(const mjModel* m, int body, int side) {
  double reach = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body || !(m->geom_contype[g] || m->geom_conaffinity[g])) continue;
    const Eigen::Vector3d p(m->geom_pos + 3 * g);
    const double* q = m->geom_quat + 4 * g;
    const Eigen::Matrix3d R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
    const Eigen::Vector3d z = side * R.row(2).transpose();  // the body's z in the geom's frame
    const double* s = m->geom_size + 3 * g;
    double extent = 0.0;  // beyond the geom's centre along the body's z
    switch (m->geom_type[g]) {
      case mjGEOM_MESH: {
        const int mesh = m->geom_dataid[g];
        const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
        extent = -INFINITY;
        for (int k = 0; k < m->mesh_vertnum[mesh]; ++k, v += 3) {
          extent = std::max(extent, z.dot(Eigen::Vector3d(v[0], v[1], v[2])));
        }
        break;
      }
      case mjGEOM_BOX:
        extent = z.cwiseAbs().dot(Eigen::Vector3d(s[0], s[1], s[2]));
        break;
      case mjGEOM_SPHERE:
        extent = s[0];
        break;
      case mjGEOM_CAPSULE:
        extent = std::abs(z.z()) * s[1] + s[0];
        break;
      case mjGEOM_CYLINDER:
        extent = std::abs(z.z()) * s[1] + s[0] * std::sqrt(std::max(0.0, 1.0 - z.z() * z.z()));
        break;
      case mjGEOM_ELLIPSOID:
        extent = z.cwiseProduct(Eigen::Vector3d(s[0], s[1], s[2])).norm();
        break;
      default:  // planes and height fields: not a hand's
        continue;
    }
    reach = std::max(reach, side * p.z() + extent);
  }
  return reach;
}

}  // namespace mmbench
