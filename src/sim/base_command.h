// The base's commanded velocity over time (scenario section base.motion).
#pragma once

#include <Eigen/Core>

#include "scenario/scenario.h"

namespace mmbench {

// Commanded planar velocity (v_x, v_y, yaw rate) of the base in {I} at time t (s).
Eigen::Vector3d BaseVelocityCommand(const BaseMotionConfig& motion, double t);

}  // namespace mmbench
