// The arrows of a picture of the task, each drawn outside the bodies it belongs to so that it can
// be seen: the wall's normal force on the tool, beside the tool, and the base's velocity, from the
// base's edge; and the legend that says what each is and its scale.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "scene/scene.h"

namespace mmbench {

// arrow scales: length per newton of wall force, per m/s of base velocity (m)
inline constexpr double kForceArrowScale = 0.02;
inline constexpr double kVelocityArrowScale = 1.0;
// the arrows' gap from the body they start beside (m)
inline constexpr double kArrowGap = 0.04;

struct Arrow {
  std::array<double, 3> from, to;  // tail and head, world frame (m)
  double width;                    // m
  std::array<float, 4> rgba;
};

// The arrows at state `d` of model `m` (its elements in `index`): the wall's normal force
// `wall_force` (N) on the tool, along -y of {I} from the wall face, kArrowGap above the tool's
// sphere; the base's velocity in the floor's plane, from kArrowGap beyond the base's edge in
// that direction, at the height of the base's top.
std::vector<Arrow> TaskArrows(const mjModel* m, const SceneIndex& index, const mjData* d,
                              double wall_force);

// The legend's lines, two columns as the overlay's: which arrow is which colour, and its scale
// (the values short, so that the overlay leaves the picture's right half free for the plot).
struct ArrowLegend {
  const char* labels;
  const char* values;
};
ArrowLegend TaskArrowLegend();

}  // namespace mmbench
