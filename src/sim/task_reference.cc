#include "sim/task_reference.h"

#include <algorithm>
#include <cmath>

#include "sim/base_command.h"

namespace mmbench {
namespace {

// minimum-jerk blend s(u) = 10u^3 - 15u^4 + 6u^5 on [t0, t1]: value, rate, acceleration
struct Blend {
  double s = 0.0, ds = 0.0, dds = 0.0;
};
Blend Quintic(double t, double t0, double t1) {
  if (t <= t0) return {};
  if (t >= t1 || t1 <= t0) return {1.0, 0.0, 0.0};
  const double T = t1 - t0;
  const double u = (t - t0) / T;
  return {u * u * u * (10.0 - 15.0 * u + 6.0 * u * u), 30.0 * u * u * (1.0 - u) * (1.0 - u) / T,
          60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (T * T)};
}

// linear fade from 1 to 0 on [t0, t1]
double Fade(double t, double t0, double t1) {
  if (t <= t0) return 1.0;
  if (t >= t1) return 0.0;
  return (t1 - t) / (t1 - t0);
}

}  // namespace

TaskReferenceGenerator::TaskReferenceGenerator(const TaskConfig& task, const BaseMotionConfig& base,
                                               const Eigen::Isometry3d& X_IT0, double y_contact)
    : task_(task), base_(base), X_IT0_(X_IT0), y_contact_(y_contact) {}

void TaskReferenceGenerator::At(double t, TaskReference& out) const {
  const TaskConfig& k = task_;
  const Eigen::Vector3d p0 = X_IT0_.translation();
  out.R = X_IT0_.linear();
  out.V.setZero();
  out.A.setZero();
  out.f.setZero();
  out.K_f.setZero();

  // x: carried along by the base's commanded forward drive
  const ForwardMotion drive = ForwardDrive(base_, t);
  out.p.x() = p0.x() + drive.x;
  out.V(0) = drive.v;
  out.A(0) = drive.a;

  // y: to the wall and back
  const Blend in = Quintic(t, k.approach_start, k.contact_start);
  // back off the wall once in full motion control, taking as long as the release did
  const Blend back = Quintic(t, k.release_end, 2.0 * k.release_end - k.release_start);
  const double span = y_contact_ - p0.y();
  out.p.y() = p0.y() + span * (in.s - back.s);
  out.V(1) = span * (in.ds - back.ds);
  out.A(1) = span * (in.dds - back.dds);

  // z: the wiping sinusoid while in contact, held where it ends
  out.p.z() = p0.z();
  if (t >= k.contact_start && k.wipe_amplitude > 0.0) {
    const double w = 2.0 * M_PI / k.wipe_period;
    const double tau = std::min(t, k.release_start) - k.contact_start;
    out.p.z() = k.wipe_center + k.wipe_amplitude * std::sin(w * tau);
    if (t < k.release_start) {
      out.V(2) = k.wipe_amplitude * w * std::cos(w * tau);
      out.A(2) = -k.wipe_amplitude * w * w * std::sin(w * tau);
    }
  }

  // motion/force mode: the force schedule and K_f, faded out over the release
  if (t >= k.contact_start && t < k.release_end) {
    // each segment's level, reached from the previous one over force_ramp
    double level = 0.0;
    for (size_t i = 0; i < k.force_times.size(); ++i) {
      if (t < k.force_times[i]) break;
      const double before = i > 0 ? k.force_levels[i - 1] : 0.0;
      const double u =
          k.force_ramp > 0.0 ? std::min(1.0, (t - k.force_times[i]) / k.force_ramp) : 1.0;
      level = before + u * (k.force_levels[i] - before);
    }
    const double fade = Fade(t, k.release_start, k.release_end);
    out.f(1) = fade * level;  // along +y, into the wall
    for (int i = 0; i < 6; ++i) out.K_f(i) = fade * k.K_f[i];
  }
}

}  // namespace mmbench
