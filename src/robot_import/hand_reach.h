// How far a hand reaches along its tool link's z: mmbench's tool is held beyond it, so that the
// tool, not the fingers, meets the wall (the fingers' collision geoms meet it as every link's do).
#pragma once

#include <mujoco/mujoco.h>

namespace mmbench {

// The farthest point of the colliding geoms of body `body` of `m` along the body's z, or with
// `side` -1 along its -z (m; 0 when none reaches past the body's origin): mesh geoms by their
// vertices, boxes by their corners, spheres, capsules, cylinders and ellipsoids by their exact
// extent along z.
double ReachAlongZ(const mjModel* m, int body, int side);

}  // namespace mmbench
