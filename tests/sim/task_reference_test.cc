// The wiping timeline (src/sim/task_reference.h) on numbers chosen here: its V and A are the
// derivatives of its p, the approach, back-off, force ramps and release fade start and end at
// their times, and the wipe is a sinusoid of the stated centre, amplitude and period.
#include "sim/task_reference.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

namespace mmbench {
namespace {

constexpr double kY0 = 0.45, kYContact = 0.77, kZ0 = 0.9;  // m

struct Timeline {
  TaskConfig task;
  BaseMotionConfig base;
  Eigen::Isometry3d X0 = Eigen::Isometry3d::Identity();

  Timeline() {
    task.approach_start = 4.0;
    task.contact_start = 9.0;
    task.release_start = 41.0;
    task.release_end = 45.0;
    task.force_times = {11.0, 20.0, 30.0};
    task.force_levels = {6.0, 12.0, 3.0};
    task.force_ramp = 2.0;
    task.K_f = {0.0, 4.0, 0.0, 0.0, 0.0, 0.0};
    task.wipe_center = kZ0;  // the tool starts at the wipe's centre height
    task.wipe_amplitude = 0.07;
    task.wipe_period = 7.0;
    base.start_time = 2.0;
    base.forward_speed = 0.3;
    base.forward_accel = 0.5;
    X0.translation() << 0.2, kY0, kZ0;
    X0.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  }
  TaskReference At(double t) const {
    TaskReference r;
    TaskReferenceGenerator(task, base, X0, kYContact).At(t, r);
    return r;
  }
};

TEST(TaskReferenceTest, VelocityAndAccelerationAreTheDerivativesOfThePosition) {
  const Timeline line;
  const TaskConfig& k = line.task;
  const double h = 1e-3;  // s
  // bounds on the third derivative of p and of V per axis, from the chosen numbers: the forward
  // drive is piecewise quadratic; the quintic blends s(u) have |s'''| <= 60, |s''''| <= 360 (per
  // T^3, T^4); the sinusoid a w^3, a w^4. The central difference errs by h^2/6 times them, plus
  // the rounding of p (|p| < 20 m: the drive travels 17 m) over 2h.
  const double T_in = k.contact_start - k.approach_start;
  const double T_back = k.release_end - k.release_start;
  const double span = kYContact - kY0;
  const double w = 2.0 * M_PI / k.wipe_period;
  const double a = k.wipe_amplitude;
  const double p3[3] = {0.0, span * 60.0 / std::pow(std::min(T_in, T_back), 3), a * w * w * w};
  const double p4[3] = {0.0, span * 360.0 / std::pow(std::min(T_in, T_back), 4), a * w * w * w * w};
  const double rounding = 2.0 * DBL_EPSILON * 20.0 / (2.0 * h);
  // where a derivative of the timeline jumps by design: the drive's end of ramp, the blends'
  // ends, the start and the hold of the wipe
  const double breaks[] = {line.base.start_time,
                           line.base.start_time + line.base.forward_speed / line.base.forward_accel,
                           k.approach_start,
                           k.contact_start,
                           k.release_start,
                           k.release_end,
                           2.0 * k.release_end - k.release_start};
  int checked = 0;
  for (double t = 0.0; t < 60.0; t += 0.0371) {
    if (std::any_of(std::begin(breaks), std::end(breaks),
                    [&](double b) { return std::abs(t - b) < 2.0 * h; })) {
      continue;
    }
    const TaskReference r = line.At(t), before = line.At(t - h), after = line.At(t + h);
    for (int i = 0; i < 3; ++i) {
      const double v = (after.p(i) - before.p(i)) / (2.0 * h);
      const double acc = (after.V(i) - before.V(i)) / (2.0 * h);
      EXPECT_NEAR(r.V(i), v, 2.0 * (h * h / 6.0 * p3[i] + rounding)) << "V " << i << " t=" << t;
      EXPECT_NEAR(r.A(i), acc, 2.0 * (h * h / 6.0 * p4[i] + rounding)) << "A " << i << " t=" << t;
    }
    EXPECT_EQ(r.V.tail<3>().norm(), 0.0);  // the orientation is held
    EXPECT_EQ(r.A.tail<3>().norm(), 0.0);
    EXPECT_TRUE(r.R.isApprox(line.X0.linear(), 1e-15));
    ++checked;
  }
  EXPECT_GT(checked, 1500);
}

TEST(TaskReferenceTest, ApproachAndBackOffStartAndEndAtTheirTimes) {
  const Timeline line;
  const TaskConfig& k = line.task;
  const double eps = 1e-6, span = kYContact - kY0;
  EXPECT_DOUBLE_EQ(line.At(k.approach_start).p.y(), kY0);
  EXPECT_GT(line.At(k.approach_start + 0.05).p.y(), kY0 + 1e-6);  // moving once started
  // the minimum-jerk blend is half way at half time and arrives at rest
  EXPECT_NEAR(line.At(0.5 * (k.approach_start + k.contact_start)).p.y(), kY0 + 0.5 * span, 1e-12);
  EXPECT_LT(line.At(k.contact_start - 0.05).p.y(), kYContact - 1e-6);
  EXPECT_DOUBLE_EQ(line.At(k.contact_start).p.y(), kYContact);
  EXPECT_EQ(line.At(k.contact_start).V(1), 0.0);
  // held at the wall until release_end, then back to the start over release_end - release_start
  EXPECT_DOUBLE_EQ(line.At(k.release_end).p.y(), kYContact);
  EXPECT_LT(line.At(k.release_end + 0.05).p.y(), kYContact - 1e-6);
  const double back_end = 2.0 * k.release_end - k.release_start;
  EXPECT_GT(line.At(back_end - 0.05).p.y(), kY0 + 1e-6);
  EXPECT_NEAR(line.At(back_end).p.y(), kY0, 1e-12);
  EXPECT_NEAR(line.At(back_end + eps).p.y(), kY0, 1e-12);
}

TEST(TaskReferenceTest, ForceRampsAndReleaseFadeHitTheirTimes) {
  const Timeline line;
  const TaskConfig& k = line.task;
  const double ramp = k.force_ramp, kf = k.K_f[1], eps = 1e-6;
  const auto f = [&](double t) { return line.At(t).f(1); };
  // motion control before contact: no force, no gain
  EXPECT_EQ(f(k.contact_start - eps), 0.0);
  EXPECT_EQ(line.At(k.contact_start - eps).K_f.norm(), 0.0);
  // in contact, the gain is on before the first force segment, which starts from zero
  EXPECT_EQ(line.At(k.contact_start).K_f(1), kf);
  EXPECT_EQ(f(10.0), 0.0);
  // each segment: linear from the previous level, reached exactly force_ramp later
  const double from[] = {0.0, 6.0, 12.0}, to[] = {6.0, 12.0, 3.0};
  for (int i = 0; i < 3; ++i) {
    const double t0 = k.force_times[i];
    EXPECT_NEAR(f(t0), from[i], 1e-12) << i;
    EXPECT_NEAR(f(t0 + 0.25 * ramp), from[i] + 0.25 * (to[i] - from[i]), 1e-12) << i;
    EXPECT_NEAR(f(t0 + 0.5 * ramp), 0.5 * (from[i] + to[i]), 1e-12) << i;
    EXPECT_GT(std::abs(f(t0 + ramp - 0.01) - to[i]), 0.004 * std::abs(to[i] - from[i])) << i;
    EXPECT_NEAR(f(t0 + ramp), to[i], 1e-12) << i;
    EXPECT_NEAR(f(t0 + ramp + 1.0), to[i], 1e-12) << i;
  }
  // the release fades force and gain linearly to zero over [release_start, release_end]
  const double last = to[2], T = k.release_end - k.release_start;
  EXPECT_NEAR(f(k.release_start), last, 1e-12);
  EXPECT_NEAR(f(k.release_start + 0.25 * T), 0.75 * last, 1e-12);
  EXPECT_NEAR(line.At(k.release_start + 0.25 * T).K_f(1), 0.75 * kf, 1e-12);
  EXPECT_NEAR(f(k.release_end - 0.01), last * 0.01 / T, 1e-12);
  EXPECT_EQ(f(k.release_end), 0.0);
  EXPECT_EQ(line.At(k.release_end).K_f.norm(), 0.0);
  EXPECT_EQ(f(k.release_end + 1.0), 0.0);
  // only the normal axis carries force and gain
  const TaskReference mid = line.At(25.0);
  for (int i = 0; i < 6; ++i) {
    if (i == 1) continue;
    EXPECT_EQ(mid.f(i), 0.0) << i;
    EXPECT_EQ(mid.K_f(i), 0.0) << i;
  }
}

TEST(TaskReferenceTest, WipeIsASinusoidOfTheStatedPeriodAndAmplitude) {
  const Timeline line;
  const TaskConfig& k = line.task;
  const double dt = 1e-3;
  double z_min = 1e9, z_max = -1e9;
  std::vector<double> rising;  // upward crossings of the centre, interpolated
  double z_prev = line.At(k.contact_start).p.z();
  EXPECT_NEAR(z_prev, k.wipe_center, 1e-12);  // starts at the centre, going up
  EXPECT_GT(line.At(k.contact_start + 0.1).p.z(), k.wipe_center);
  for (double t = k.contact_start + dt; t < k.release_start; t += dt) {
    const double z = line.At(t).p.z();
    z_min = std::min(z_min, z);
    z_max = std::max(z_max, z);
    if (z_prev < k.wipe_center && z >= k.wipe_center) {
      rising.push_back(t - dt * (z - k.wipe_center) / (z - z_prev));
    }
    z_prev = z;
  }
  // sampling at dt misses a peak by at most a w^2 dt^2 / 8
  const double w = 2.0 * M_PI / k.wipe_period;
  const double miss = k.wipe_amplitude * w * w * dt * dt / 8.0 + 1e-12;
  EXPECT_NEAR(z_max, k.wipe_center + k.wipe_amplitude, miss);
  EXPECT_NEAR(z_min, k.wipe_center - k.wipe_amplitude, miss);
  // 32 s of a 7 s period: crossings at 7, 14, 21, 28 s after the start
  ASSERT_EQ(rising.size(), 4u);
  for (size_t i = 0; i < rising.size(); ++i) {
    EXPECT_NEAR(rising[i] - k.contact_start, (i + 1) * k.wipe_period, 1e-6) << i;
  }
  // held where it ends once released, at rest
  const TaskReference end = line.At(k.release_start), later = line.At(k.release_start + 10.0);
  EXPECT_NEAR(later.p.z(), end.p.z(), 1e-15);
  EXPECT_EQ(later.V(2), 0.0);
  EXPECT_EQ(later.A(2), 0.0);
  // and no wipe before contact
  EXPECT_EQ(line.At(k.contact_start - dt).p.z(), kZ0);
}

}  // namespace
}  // namespace mmbench
