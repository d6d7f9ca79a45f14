#include "robot_import/task_limits.h"

#include <algorithm>
#include <cmath>

#include "config/problems.h"
#include "config/yaml_writer.h"
#include "model/nominal_model.h"
#include "robot_import/pose_solver.h"
#include "robot_import/reference_path.h"
#include "scene/scene.h"
#include "sim/run_scenario.h"

namespace mmbench {
namespace {

constexpr double kSamplePeriod = 0.02;  // s between the reference's samples
constexpr double kScaleStep = 0.9;      // each try scales by this

// Peaks of the reference of `s` over its duration.
TaskLimits Evaluate(const Scenario& s, const std::vector<double>& velocity,
                    const std::vector<double>& effort, const std::string& source) {
  const Scene scene(s);
  const int n = scene.index().arm_joints();
  const NominalModel model = MakeNominalModel(s);
  NominalDynamics dynamics(model);
  NominalTerms terms;
  terms.Resize(n);
  const ReferencePath path = SolveReferencePath(s, scene, model, kSamplePeriod);
  if (path.left_reach_at >= 0.0) {
    throw InputError({source, 0, 0}, "",
                     "the wiping task's reference leaves the arm's reach at t = " +
                         FormatDouble(std::round(path.left_reach_at * 100) / 100) +
                         " s (docs/robot_import.md#rated-limits)");
  }
  const std::vector<Eigen::VectorXd>& q = path.q;
  const std::vector<Eigen::Vector3d>& force_A = path.force_A;
  const int samples = static_cast<int>(q.size());

  // speeds by central differences, accelerations by second differences limited by minmod (the
  // smallest of the three around a sample where they agree in sign, else 0): the reference's
  // velocity steps (the wipe starting at full speed at contact_start, stopping at release_start)
  // count as steps, as the controllers meet them, not as unbounded accelerations; torques by
  // inverse dynamics
  const auto second = [&](int k) {
    return Eigen::VectorXd((q[k + 1] - 2 * q[k] + q[k - 1]) / (kSamplePeriod * kSamplePeriod));
  };
  TaskLimits peaks;
  peaks.samples = samples;
  for (int k = 1; k + 1 < samples; ++k) {
    const Eigen::VectorXd qd = (q[k + 1] - q[k - 1]) / (2 * kSamplePeriod);
    Eigen::VectorXd qdd = second(k);
    for (int j : {k - 1, k + 1}) {
      if (j < 1 || j + 1 >= samples) continue;
      const Eigen::VectorXd other = second(j);
      for (int i = 0; i < n; ++i) {
        qdd(i) = qdd(i) * other(i) <= 0.0
                     ? 0.0
                     : std::copysign(std::min(std::abs(qdd(i)), std::abs(other(i))), qdd(i));
      }
    }
    dynamics.Compute(q[k], qd, terms);
    const double sigma = SingularityDistance(terms.J);
    if (k == 1 || sigma < peaks.min_singular) {
      peaks.min_singular = sigma;
      peaks.singular_time = k * kSamplePeriod;
    }
    Eigen::VectorXd tau =
        terms.M * qdd + terms.C * qd + terms.G + terms.J.topRows<3>().transpose() * force_A[k];
    for (int i = 0; i < n; ++i) {
      const double speed = std::abs(qd(i)), torque = std::abs(tau(i)) + s.robot.joint_friction +
                                                     s.robot.joint_damping * speed;
      peaks.speed.Take(speed, velocity[i], i + 1, k * kSamplePeriod);
      peaks.torque.Take(torque, effort[i], i + 1, k * kSamplePeriod);
    }
  }
  return peaks;
}

// the task of `base` with its speeds and forces scaled: the wipe's period lengthened and the
// base's forward speed and its sway's and yaw's amplitudes lowered by `speed`; the approach
// (started earlier) and the release (ended later, the back-off after it as long, the run as much
// longer) lengthened by 1 / `speed`; the force levels times `force`
Scenario Scaled(const Scenario& base, double speed, double force) {
  Scenario s = base;
  TaskConfig& k = s.task;
  k.approach_start = std::max(0.0, k.contact_start - (k.contact_start - k.approach_start) / speed);
  const double release_end = k.release_start + (k.release_end - k.release_start) / speed;
  s.duration += 2.0 * (release_end - k.release_end);
  k.release_end = release_end;
  s.task.wipe_period /= speed;
  s.base.motion.forward_speed *= speed;
  s.base.motion.lateral_amplitude *= speed;  // its periods kept: their phase at the release too
  s.base.motion.yaw_amplitude *= speed;
  for (double& f : s.task.force_levels) f *= force;
  return s;
}

}  // namespace

TaskLimits FitTaskToLimits(Scenario& mine, const std::vector<double>& velocity,
                           const std::vector<double>& effort, const std::string& source) {
  double speed = 1.0, force = 1.0;
  TaskLimits p = Evaluate(mine, velocity, effort, source);
  const TaskLimits first = p;
  while (!p.speed.Fits() && speed * kScaleStep >= kMinTaskScale - 1e-12) {
    speed *= kScaleStep;
    p = Evaluate(Scaled(mine, speed, force), velocity, effort, source);
  }
  while (p.speed.Fits() && !p.torque.Fits() && force * kScaleStep >= kMinTaskScale - 1e-12) {
    force *= kScaleStep;
    p = Evaluate(Scaled(mine, speed, force), velocity, effort, source);
  }
  if (!p.speed.Fits() || !p.torque.Fits()) {
    const TaskLimits& q = p;
    const std::string what =
        !q.speed.Fits()
            ? "joint " + std::to_string(q.speed.joint) + " at " + FormatMilli(q.speed.value) +
                  " rad/s at t = " + FormatMilli(q.speed.time) + " s, over " +
                  FormatMilli(kLimitMargin) + " of its rated " + FormatMilli(q.speed.limit)
            : "joint " + std::to_string(q.torque.joint) + " needing " +
                  FormatMilli(q.torque.value) + " N m at t = " + FormatMilli(q.torque.time) +
                  " s, over " + FormatMilli(kLimitMargin) + " of its rated " +
                  FormatMilli(q.torque.limit);
    throw InputError(
        {source, 0, 0}, "",
        "the arm cannot do the wiping task within its rated limits: at the UR5e's task its "
        "reference needs joint " +
            std::to_string(first.speed.joint) + " at " + FormatMilli(first.speed.value) +
            " rad/s (rated " + FormatMilli(first.speed.limit) + ") and joint " +
            std::to_string(first.torque.joint) + " " + FormatMilli(first.torque.value) +
            " N m (rated " + FormatMilli(first.torque.limit) + "); slowed to " +
            FormatMilli(speed) + " and its force to " + FormatMilli(force) +
            " of the UR5e's, it still has " + what + " (docs/robot_import.md#rated-limits)");
  }
  p.speed_scale = speed;
  p.force_scale = force;
  mine = Scaled(mine, speed, force);
  return p;
}

}  // namespace mmbench
