// Rigid-body arithmetic of the importer over URDF data: poses, a joint's motion, and inertias
// moved between frames and summed (parallel-axis theorem), to lump links onto one body.
#pragma once

#include <urdf_model/joint.h>
#include <urdf_model/link.h>
#include <urdf_model/pose.h>

#include <Eigen/Geometry>

namespace mmbench {

Eigen::Isometry3d FromUrdf(const urdf::Pose& p);
urdf::Pose ToUrdf(const Eigen::Isometry3d& X);

// The child link's frame in the parent link's frame with `joint` at position `q` (rad or m;
// ignored for a fixed joint).
Eigen::Isometry3d JointPose(const urdf::Joint& joint, double q);

// Mass, centre of mass and inertia tensor about the centre of mass, in one frame.
struct RigidInertia {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

// The link's <inertial> in the link frame (zero mass when it has none), made physical where its
// principal moments break the triangle inequality (the smaller two summing to less than the
// largest, which MuJoCo refuses and CAD exports sometimes give): the smaller two raised by half
// the deficit each (plus 1e-6 of the largest), so that they sum to the largest; the deficit
// (kg m^2, 0 when none) into `raised`.
RigidInertia LinkInertia(const urdf::Link& link, double* raised = nullptr);
// `a` given in frame F, expressed in frame G, where X_GF is F's pose in G.
RigidInertia Moved(const RigidInertia& a, const Eigen::Isometry3d& X_GF);
// The two bodies as one (both in the same frame): masses added, the centre of mass their
// weighted mean, the tensors moved to it by the parallel-axis theorem and added.
RigidInertia Sum(const RigidInertia& a, const RigidInertia& b);

}  // namespace mmbench
