// The random base motion (src/sim/base_command.h, base.motion.random_rms and random_band): each
// axis has the stated RMS, independently of the others, and only frequencies inside the band;
// the same seed repeats it, another seed changes it. The forward drive's stop and go: velocity
// and acceleration the derivatives of the position, ramps at the stated acceleration, at rest in
// the second half of every period, the same distance each period.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "sim/base_command.h"

namespace mmbench {
namespace {

BaseMotionConfig RandomMotion() {
  BaseMotionConfig m;
  m.start_time = 3.0;
  m.random_rms = {0.05, 0.03, 0.08};  // v_x, v_y (m/s), yaw rate (rad/s)
  m.random_band = {0.15, 0.4};        // Hz
  return m;
}

TEST(BaseMotionTest, EachAxisHasTheStatedRmsOverSeeds) {
  // At a fixed time, over seeds, an axis is rms sqrt(2/N) sum_i sin(theta_i) with N tones whose
  // phases theta_i are independent and uniform, so E[v^2] = rms^2 and
  // Var(v^2) / rms^4 = (E[S^4] - E[S^2]^2) / (N/2)^2 = (3N/8 + 3N(N-1)/4 - N^2/4) / (N^2/4),
  // 29/16 for N = 8. The mean square of S seeds is within 5 standard errors of rms^2.
  const BaseMotionConfig m = RandomMotion();
  const int N = BaseCommand::kRandomTones, seeds = 20000;
  const double rel_var = (3.0 * N / 8 + 3.0 * N * (N - 1) / 4 - N * N / 4.0) / (N * N / 4.0);
  for (double t : {m.start_time + 1.5, m.start_time + 400.0}) {
    double sum[3] = {}, sum_sq[3] = {}, cross[3] = {};
    for (int seed = 0; seed < seeds; ++seed) {
      const Eigen::Vector3d v = BaseCommand(m, seed).Velocity(t);
      for (int a = 0; a < 3; ++a) {
        sum[a] += v(a);
        sum_sq[a] += v(a) * v(a);
        cross[a] += v(a) * v((a + 1) % 3);
      }
    }
    for (int a = 0; a < 3; ++a) {
      const double rms2 = m.random_rms[a] * m.random_rms[a];
      EXPECT_NEAR(sum_sq[a] / seeds / rms2, 1.0, 5.0 * std::sqrt(rel_var / seeds))
          << "axis " << a << " t=" << t;
      EXPECT_NEAR(sum[a] / seeds, 0.0, 5.0 * m.random_rms[a] / std::sqrt(seeds))
          << "axis " << a << " t=" << t;
      // the axes are independent: their correlation is within 5 standard errors, 1/sqrt(S)
      const int b = (a + 1) % 3;
      EXPECT_NEAR(cross[a] / std::sqrt(sum_sq[a] * sum_sq[b]), 0.0, 5.0 / std::sqrt(seeds))
          << "axes " << a << ", " << b << " t=" << t;
    }
  }
}

TEST(BaseMotionTest, OnlyFrequenciesInsideTheBand) {
  // one seed's velocity over 1638 s at 10 Hz, Hann-windowed: the spectrum's power lies within
  // 0.01 Hz (16 bins; the window's leakage there is below -80 dB) of the band
  const BaseMotionConfig m = RandomMotion();
  const BaseCommand command(m, 11);
  const int n = 16384;
  const double dt = 0.1, df = 1.0 / (n * dt);
  std::vector<Eigen::Vector3d> x(n);
  double total[3] = {};
  for (int i = 0; i < n; ++i) {
    const double hann = 0.5 * (1.0 - std::cos(2.0 * M_PI * i / n));
    x[i] = hann * command.Velocity(m.start_time + 1.0 + i * dt);
    for (int a = 0; a < 3; ++a) total[a] += x[i](a) * x[i](a);
  }
  const int k_lo = static_cast<int>((m.random_band[0] - 0.01) / df);
  const int k_hi = static_cast<int>((m.random_band[1] + 0.01) / df) + 1;
  std::vector<std::complex<double>> twiddle(n);
  for (int i = 0; i < n; ++i) twiddle[i] = std::polar(1.0, -2.0 * M_PI * i / n);
  double in_band[3] = {};
  for (int k = k_lo; k <= k_hi; ++k) {
    std::complex<double> X[3];
    for (int i = 0; i < n; ++i) {
      const std::complex<double> e = twiddle[(1L * k * i) % n];
      for (int a = 0; a < 3; ++a) X[a] += x[i](a) * e;
    }
    // the bin and its mirror at -f (Parseval: sum |x|^2 = sum over all bins |X|^2 / n)
    for (int a = 0; a < 3; ++a) in_band[a] += 2.0 * std::norm(X[a]) / n;
  }
  for (int a = 0; a < 3; ++a) {
    ASSERT_GT(total[a], 0.0) << a;
    EXPECT_GT(in_band[a] / total[a], 0.999) << "axis " << a;
  }
}

TEST(BaseMotionTest, TheSameSeedRepeatsAnotherChangesIt) {
  const BaseMotionConfig m = RandomMotion();
  const BaseCommand a(m, 7), again(m, 7), other(m, 8);
  double differ[3] = {};
  for (double t = 0.0; t < 60.0; t += 0.05) {
    const Eigen::Vector3d v = a.Velocity(t);
    EXPECT_EQ(v, again.Velocity(t)) << t;
    for (int k = 0; k < 3; ++k)
      differ[k] = std::max(differ[k], std::abs(v(k) - other.Velocity(t)(k)));
    if (t < m.start_time) {
      EXPECT_EQ(v.norm(), 0.0) << "before the start " << t;
    }
  }
  for (int k = 0; k < 3; ++k) EXPECT_GT(differ[k], 0.5 * m.random_rms[k]) << "axis " << k;
}

TEST(BaseMotionTest, StopAndGoRampsCruisesAndRestsEachPeriod) {
  BaseMotionConfig m;
  m.start_time = 2.0;
  m.forward_speed = -0.5;  // backwards: the signs follow the speed's
  m.forward_accel = 2.0;
  m.stop_go_period = 4.0;  // 0.25 s ramps, 1.5 s cruise, 2 s rest
  const double h = 1e-6;
  double peak_accel = 0.0;
  for (double t = 0.0; t < 14.0; t += 0.01) {
    const ForwardMotion now = ForwardDrive(m, t);
    const ForwardMotion ahead = ForwardDrive(m, t + h), behind = ForwardDrive(m, t - h);
    EXPECT_NEAR(now.v, (ahead.x - behind.x) / (2.0 * h), 1e-6) << t;
    const double tau = std::fmod(t - 2.0, 4.0);
    const bool ramp = t > 2.0 && (tau < 0.25 || (tau > 1.75 && tau < 2.0));
    const bool kink = std::min({tau, std::abs(tau - 0.25), std::abs(tau - 1.75),
                                std::abs(tau - 2.0), 4.0 - tau}) < 2.0 * h;
    if (ramp && !kink) {
      EXPECT_NEAR(now.a, (ahead.v - behind.v) / (2.0 * h), 1e-6) << t;
      EXPECT_NEAR(std::abs(now.a), 2.0, 1e-12) << t;
    }
    peak_accel = std::max(peak_accel, std::abs(now.a));
    if (t > 2.0 && tau > 2.0) {
      EXPECT_EQ(now.v, 0.0) << t;
      EXPECT_EQ(now.a, 0.0) << t;
    }
    if (t > 2.0 && tau > 0.25 && tau < 1.75) {
      EXPECT_NEAR(now.v, -0.5, 1e-12) << t;
    }
  }
  EXPECT_EQ(peak_accel, 2.0);
  // each period 0.5 m/s over 2 s less a quarter second of ramps: 0.875 m, backwards
  EXPECT_NEAR(ForwardDrive(m, 6.0).x, -0.875, 1e-12);
  EXPECT_NEAR(ForwardDrive(m, 14.0).x, -3.0 * 0.875, 1e-12);
  EXPECT_NEAR(ForwardDrive(m, 15.0).x - ForwardDrive(m, 11.0).x, -0.875, 1e-12);
  // without stop and go: the ramp and cruise alone
  m.stop_go_period = 0.0;
  EXPECT_NEAR(ForwardDrive(m, 12.0).x, -(0.5 * 0.5 * 0.25 + 0.5 * 9.75), 1e-12);
}

// The excursion the random changes add to the base's planar pose, integrated from the commanded
// velocity (trapezoids of 0.05 s from the start) over 2,000 seeds and 10-60 s after the start:
// its RMS per axis is RandomExcursionRms's within 10 %. The formula leaves out the first
// second's fade-in, which lowers the tones' offsets: measured, 0.94-0.96 of it.
TEST(BaseMotionTest, TheRandomChangesExcursionHasItsStatedRms) {
  const BaseMotionConfig m = RandomMotion();
  const Eigen::Vector3d want = RandomExcursionRms(m);
  const double dt = 0.05;
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  int count = 0;
  for (int seed = 0; seed < 2000; ++seed) {
    const BaseCommand command(m, seed);
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = command.Velocity(m.start_time);
    for (double tau = dt; tau <= 60.0 + 1e-9; tau += dt) {
      const Eigen::Vector3d next = command.Velocity(m.start_time + tau);
      p += 0.5 * dt * (v + next);
      v = next;
      if (tau >= 10.0 && std::fmod(tau + 1e-9, 1.0) < dt) {  // once a second
        sum_sq += p.cwiseProduct(p);
        ++count;
      }
    }
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(std::sqrt(sum_sq(a) / count) / want(a), 1.0, 0.1) << "axis " << a;
  }
}

}  // namespace
}  // namespace mmbench
