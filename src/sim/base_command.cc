#include "sim/base_command.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace mmbench {

ForwardMotion ForwardDrive(const BaseMotionConfig& m, double t) {
  const double tau = t - m.start_time;
  if (tau <= 0.0 || m.forward_speed == 0.0) return {};
  // ramp at forward_accel up to forward_speed, then cruise; stop and go: ramp down again to rest
  // at half the period, rest, and start over, each period covering the same distance
  const double sign = m.forward_speed > 0.0 ? 1.0 : -1.0;
  const double speed = std::abs(m.forward_speed), a = m.forward_accel;
  const double t_ramp = speed / a;
  double x0 = 0.0, u = tau;  // distance of the periods done, time into this one
  if (m.stop_go_period > 0.0) {
    const double drive = 0.5 * m.stop_go_period;  // ramps and cruise
    const double periods = std::floor(tau / m.stop_go_period);
    x0 = periods * speed * (drive - t_ramp);
    u = tau - periods * m.stop_go_period;
    if (u >= drive) return {sign * (x0 + speed * (drive - t_ramp)), 0.0, 0.0};
    if (u > drive - t_ramp) {
      const double left = drive - u;  // until rest
      return {sign * (x0 + speed * (drive - t_ramp) - 0.5 * a * left * left), sign * a * left,
              -sign * a};
    }
  }
  if (u < t_ramp) return {sign * (x0 + 0.5 * a * u * u), sign * a * u, sign * a};
  return {sign * (x0 + 0.5 * speed * t_ramp + speed * (u - t_ramp)), sign * speed, 0.0};
}

Eigen::Vector3d RandomExcursionRms(const BaseMotionConfig& m) {
  const double omega = 2.0 * M_PI * std::sqrt(m.random_band[0] * m.random_band[1]);
  return Eigen::Vector3d(m.random_rms[0], m.random_rms[1], m.random_rms[2]) * std::sqrt(2.0) /
         omega;
}

Eigen::Isometry3d MovedBase(const Eigen::Isometry3d& X_IB, const Eigen::Vector3d& planar) {
  Eigen::Isometry3d moved = X_IB;
  moved.pretranslate(Eigen::Vector3d(planar.x(), planar.y(), 0.0));
  moved.rotate(Eigen::AngleAxisd(planar.z(), Eigen::Vector3d::UnitZ()));
  return moved;
}

BaseCommand::BaseCommand(const BaseMotionConfig& motion, std::uint64_t seed) : motion_(motion) {
  // a stream of its own, so that the sensor noise of the same seed is independent of it;
  // uniform numbers from the generator's bits, identical on every standard library
  std::mt19937_64 rng(seed ^ 0x6261736573656564ULL);
  const auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (auto& axis : tones_) {
    for (Tone& tone : axis) {
      const double f =
          motion.random_band[0] + (motion.random_band[1] - motion.random_band[0]) * uniform();
      tone.omega = 2.0 * M_PI * f;
      tone.phase = 2.0 * M_PI * uniform();
    }
  }
}

Eigen::Vector3d BaseCommand::Velocity(double t) const {
  const BaseMotionConfig& m = motion_;
  const double tau = t - m.start_time;
  if (tau < 0.0) return Eigen::Vector3d::Zero();
  const double w_lat = 2.0 * M_PI / m.lateral_period;
  const double w_yaw = 2.0 * M_PI / m.yaw_period;
  // derivatives of y = A sin(w tau) and yaw = B sin(w tau)
  Eigen::Vector3d v(ForwardDrive(m, t).v, m.lateral_amplitude * w_lat * std::cos(w_lat * tau),
                    m.yaw_amplitude * w_yaw * std::cos(w_yaw * tau));
  // random changes: N unit sinusoids have an RMS of sqrt(N/2)
  const double fade = std::min(1.0, tau);
  const double scale = fade * std::sqrt(2.0 / kRandomTones);
  for (int axis = 0; axis < 3; ++axis) {
    if (m.random_rms[axis] == 0.0) continue;
    double sum = 0.0;
    for (const Tone& tone : tones_[axis]) sum += std::sin(tone.omega * tau + tone.phase);
    v(axis) += m.random_rms[axis] * scale * sum;
  }
  return v;
}

BaseDriver::BaseDriver(const BaseConfig& config, std::uint64_t seed)
    : command_(config.motion, seed), kp_(config.kp_position) {}

Eigen::Vector3d BaseDriver::Step(double t, double dt, const Eigen::Vector3d& pose) {
  const Eigen::Vector3d v = command_.Velocity(t);
  const Eigen::Vector3d drive = v + kp_ * (pose_command_ - pose);
  pose_command_ += dt * v;
  return drive;
}

}  // namespace mmbench
