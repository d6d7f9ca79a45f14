#include "sim/wall_contact.h"

#include <algorithm>
#include <cmath>

namespace mmbench {

WallContact::WallContact(const Scene& scene, const WallConfig& wall)
    : scene_(scene), wall_(wall), radius_(scene.ToolRadius()) {}

const WallContactState& WallContact::Apply(const mjModel* m, mjData* d) {
  const SceneIndex& x = scene_.index();
  mjtNum* wrench = d->xfrc_applied + 6 * x.body_tool;
  std::fill(wrench, wrench + 6, 0.0);

  // the sphere's centre, its twist, and the deepest point toward the wall (+y)
  const Eigen::Vector3d p_center(d->site_xpos + 3 * x.site_tool);
  mjtNum twist[6];  // [angular; linear] at the sphere's centre
  mj_objectVelocity(m, d, mjOBJ_SITE, x.site_tool, twist, 0);
  const Eigen::Vector3d w(twist[0], twist[1], twist[2]);
  const Eigen::Vector3d v_center(twist[3], twist[4], twist[5]);
  const Eigen::Vector3d r = radius_ * Eigen::Vector3d::UnitY();

  state_.penetration = p_center.y() + radius_ - wall_.face_y;
  state_.penetration_rate = v_center.y();
  state_.normal_force = 0.0;
  state_.friction.setZero();
  if (state_.penetration <= 0.0) return state_;

  // spring-damper along the normal, never pulling; friction against the sliding velocity
  state_.normal_force =
      std::max(0.0, wall_.stiffness * state_.penetration + wall_.damping * state_.penetration_rate);
  Eigen::Vector3d v_slip = v_center + w.cross(r);
  v_slip.y() = 0.0;
  state_.friction = -wall_.friction * state_.normal_force * v_slip /
                    std::sqrt(v_slip.squaredNorm() + kStickSpeed * kStickSpeed);

  // as a wrench at the body's centre of mass (MuJoCo's convention for xfrc_applied)
  const Eigen::Vector3d force = state_.friction - state_.normal_force * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d arm = p_center + r - Eigen::Vector3d(d->xipos + 3 * x.body_tool);
  const Eigen::Vector3d torque = arm.cross(force);
  for (int k = 0; k < 3; ++k) {
    wrench[k] = force(k);
    wrench[3 + k] = torque(k);
  }
  return state_;
}

double LinkWallForce(const mjModel* m, const mjData* d) {
  double force = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    mjtNum wrench[6];  // in the contact frame, normal first
    mj_contactForce(m, d, i, wrench);
    force += wrench[0];
  }
  return force;
}

}  // namespace mmbench
