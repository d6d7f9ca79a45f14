// Whether an imported arm can do the wiping task within its rated limits: the task's reference
// along its whole timeline (the tool's reference relative to the mount as the base's commanded
// path, random changes left out, carries it) solved by nominal inverse kinematics (a redundant
// arm where its null-space PD holds it: robot_import/pose_solver.h), and the
// torques it needs by the nominal inverse dynamics with the desired contact force and the
// scenario's joint friction; peak joint speeds against the URDF's velocity limits and peak
// torques against its effort limits, each within kLimitMargin. Where they are exceeded the task
// is slowed (the wipe's, the base's, the approach's and the release's motions together) and its
// desired force lowered to fit;
// where it does not fit at kMinTaskScale, refused (docs/robot_import.md#rated-limits).
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace mmbench {

// the reference may use this fraction of a rated limit: the rest is the controllers' feedback's
inline constexpr double kLimitMargin = 0.8;
// the task slowed, or its force lowered, down to this fraction of the UR5e's at most
inline constexpr double kMinTaskScale = 0.25;

// the largest of a quantity against its limit over the joints and the timeline
struct Peak {
  double value = 0.0, limit = 0.0;  // rad/s (m/s) or N m (N)
  int joint = 0;                    // 1-based
  double time = 0.0;                // s
  bool Fits() const { return value <= kLimitMargin * limit; }
  void Take(double v, double lim, int j, double t) {
    if (limit == 0.0 || v / lim > value / limit) *this = {v, lim, j, t};
  }
};

struct TaskLimits {
  double speed_scale = 1.0;  // the wipe's and the base's speeds times this (-)
  double force_scale = 1.0;  // the desired force levels times this (-)
  Peak speed, torque;        // of the (scaled) reference
  // its nearest approach to a singularity (robot_import/pose_solver.h: SingularityDistance;
  // m/rad) and when
  double min_singular = 0.0, singular_time = 0.0;
  int samples = 0;
};

// Evaluates the task of `mine` (its scene, nominal model, initial_q, wall and task as laid out)
// against `velocity` and `effort` (per moving joint), scales it to fit, writing the scaled task
// and base motion into `mine`. Throws InputError naming `source` with the figures when it
// cannot fit.
TaskLimits FitTaskToLimits(Scenario& mine, const std::vector<double>& velocity,
                           const std::vector<double>& effort, const std::string& source);

}  // namespace mmbench
