// The tool-wall contact, applied by mmbench itself as a force on the tool at every physics step,
// so that the wall's stiffness (N/m) and damping (N s/m) mean exactly what they say:
//   normal force   f_n = max(0, k x + b x_dot)   for penetration x > 0 of the tool sphere,
//   friction       f_t = -mu f_n v_t / sqrt(|v_t|^2 + v_s^2)   (Coulomb, regularised below v_s),
// both at the contact point on the sphere, pushing the tool out of the wall plane y = face_y.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include "scene/scene.h"

namespace mmbench {

// The contact at one physics step.
struct WallContactState {
  double penetration = 0.0;       // depth of the sphere beyond the wall face, > 0 in contact (m)
  double penetration_rate = 0.0;  // its rate (m/s)
  double normal_force = 0.0;      // force the wall exerts on the tool along -y (N), >= 0
  Eigen::Vector3d friction = Eigen::Vector3d::Zero();  // friction on the tool, in {I} (N)
};

class WallContact {
 public:
  // speed below which friction is viscous rather than Coulomb (m/s)
  static constexpr double kStickSpeed = 0.005;

  WallContact(const Scene& scene, const WallConfig& wall);

  // Evaluates the contact from the positions and velocities of `d` (after mj_step1 of `m`, the
  // scene's model or a copy of it) and writes it as the tool body's applied wrench
  // (d->xfrc_applied); returns it.
  const WallContactState& Apply(const mjModel* m, mjData* d);
  const WallContactState& state() const { return state_; }

 private:
  const Scene& scene_;
  WallConfig wall_;
  double radius_;
  WallContactState state_;
};

// The normal force of the arm's links on the wall after a physics step (mj_step2) of `m`: the
// sum over MuJoCo's contacts, since in the scene only the links collide, and only with the wall
// (N). The tool's contact is not among them: mmbench applies it itself (WallContact).
double LinkWallForce(const mjModel* m, const mjData* d);

}  // namespace mmbench
