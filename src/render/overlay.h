// The text on each frame: simulated time, controller, desired and measured normal force, and
// the legend of the arrows (render/task_arrows.h).
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "controllers/controller.h"
#include "scene/scene.h"

namespace mmbench {

// Two columns of lines, labels on the left and values on the right (mjr_overlay's layout).
struct OverlayText {
  std::string labels;
  std::string values;
};

// The force the tool applies to the wall along its normal, +y of {I} (N), from the flange
// sensor: (R_IS f_S + m_tool g).y (docs/frames.md). The sensor sample of state `d` after the
// velocity stage is the one of the preceding physics step.
double MeasuredNormalForce(const mjModel* m, const SceneIndex& index, const mjData* d);

// The overlay of state `d` under `controller` (its id), with the desired normal force
// reference.f(1) of the latest control tick.
OverlayText FrameOverlay(const mjModel* m, const SceneIndex& index, const mjData* d,
                         const TaskReference& reference, const std::string& controller);

}  // namespace mmbench
