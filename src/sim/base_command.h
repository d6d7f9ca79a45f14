// The base's commanded motion over time (scenario section base.motion). Planar: the drives move
// the base in x, y and yaw; on the suspension its heave, roll and pitch are the springs' and the
// floor's (docs/suspension.md), never commanded, and the path follower reads the planar joints.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "scenario/scenario.h"

namespace mmbench {

// The commanded forward (world x) drive: position travelled since start_time, speed, acceleration.
struct ForwardMotion {
  double x = 0.0, v = 0.0, a = 0.0;  // m, m/s, m/s^2
};
ForwardMotion ForwardDrive(const BaseMotionConfig& motion, double t);

// The RMS over draws and time of the excursion that the random changes add to the base's planar
// pose (x, y in m, yaw in rad): a velocity tone of amplitude a at omega adds a / omega of offset
// and as much of swing, so over tones of uniform frequency in the band the RMS is
// random_rms sqrt(2 E[1 / omega^2]) = random_rms sqrt(2) / (2 pi sqrt(f_low f_high)) (the first
// second's fade-in left out, which lowers it by a few per cent).
Eigen::Vector3d RandomExcursionRms(const BaseMotionConfig& motion);

// The base's pose `X_IB` moved by `planar` (x, y in {I}, m; yaw about its own z, rad).
Eigen::Isometry3d MovedBase(const Eigen::Isometry3d& X_IB, const Eigen::Vector3d& planar);

class BaseCommand {
 public:
  // The random velocity changes are drawn from `seed`; the same seed gives the same motion.
  BaseCommand(const BaseMotionConfig& motion, std::uint64_t seed);

  // Commanded planar velocity (v_x, v_y, yaw rate) of the base in {I} at time t (s).
  Eigen::Vector3d Velocity(double t) const;

  static constexpr int kRandomTones = 8;  // sinusoids per axis of the random changes

 private:
  struct Tone {
    double omega, phase;  // rad/s, rad
  };
  BaseMotionConfig motion_;
  std::array<std::array<Tone, kRandomTones>, 3> tones_;
};

// The base's own path follower: it integrates the commanded velocity into a commanded planar
// pose and adds kp_position times the measured pose's error from it to what the drives track.
class BaseDriver {
 public:
  BaseDriver(const BaseConfig& config, std::uint64_t seed);

  // The velocity (v_x, v_y, yaw rate) for the drives at time t, given the base's planar pose
  // (x, y, yaw) in {I}; then advances the commanded pose by dt.
  Eigen::Vector3d Step(double t, double dt, const Eigen::Vector3d& pose);

 private:
  BaseCommand command_;
  double kp_;
  Eigen::Vector3d pose_command_ = Eigen::Vector3d::Zero();
};

}  // namespace mmbench
