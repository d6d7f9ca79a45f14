#include "sim/base_command.h"

#include <algorithm>
#include <cmath>

namespace mmbench {

Eigen::Vector3d BaseVelocityCommand(const BaseMotionConfig& m, double t) {
  const double tau = t - m.start_time;
  if (tau < 0.0) return Eigen::Vector3d::Zero();
  const double ramp = std::min(std::abs(m.forward_speed), m.forward_accel * tau);
  const double w_lat = 2.0 * M_PI / m.lateral_period;
  const double w_yaw = 2.0 * M_PI / m.yaw_period;
  // derivatives of y = A sin(w tau) and yaw = B sin(w tau)
  return {std::copysign(ramp, m.forward_speed), m.lateral_amplitude * w_lat * std::cos(w_lat * tau),
          m.yaw_amplitude * w_yaw * std::cos(w_yaw * tau)};
}

}  // namespace mmbench
