#include "robot_import/rigid_body.h"

#include <Eigen/Eigenvalues>

namespace mmbench {

Eigen::Isometry3d FromUrdf(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

urdf::Pose ToUrdf(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  urdf::Pose p;
  p.position = urdf::Vector3(X.translation().x(), X.translation().y(), X.translation().z());
  p.rotation = urdf::Rotation(q.x(), q.y(), q.z(), q.w());
  return p;
}

Eigen::Isometry3d JointPose(const urdf::Joint& joint, double q) {
  Eigen::Isometry3d X = FromUrdf(joint.parent_to_joint_origin_transform);
  const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  if (joint.type == urdf::Joint::PRISMATIC) {
    X.translate(q * axis);
  } else if (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS) {
    X.rotate(Eigen::AngleAxisd(q, axis.normalized()));
  }
  return X;
}

RigidInertia LinkInertia(const urdf::Link& link, double* raised) {
  RigidInertia r;
  if (raised) *raised = 0.0;
  if (!link.inertial) return r;
  const urdf::Inertial& in = *link.inertial;
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Isometry3d X = FromUrdf(in.origin);  // the inertial frame in the link frame
  r.mass = in.mass;
  r.com = X.translation();
  // the principal moments, ascending, raised to the triangle inequality
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(I);
  Eigen::Vector3d d = principal.eigenvalues();
  const double deficit = d(2) - d(0) - d(1);
  if (deficit > 0.0) {
    d.head<2>().array() += 0.5 * deficit + 1e-6 * d(2);
    I = principal.eigenvectors() * d.asDiagonal() * principal.eigenvectors().transpose();
    if (raised) *raised = deficit;
  }
  r.inertia = X.linear() * I * X.linear().transpose();
  return r;
}

RigidInertia Moved(const RigidInertia& a, const Eigen::Isometry3d& X_GF) {
  RigidInertia r = a;
  r.com = X_GF * a.com;
  r.inertia = X_GF.linear() * a.inertia * X_GF.linear().transpose();
  return r;
}

RigidInertia Sum(const RigidInertia& a, const RigidInertia& b) {
  if (!(b.mass > 0.0)) return a;
  if (!(a.mass > 0.0)) return b;
  RigidInertia r;
  r.mass = a.mass + b.mass;
  r.com = (a.mass * a.com + b.mass * b.com) / r.mass;
  // the tensor of a point mass m at offset d from the reference point: m (|d|^2 E - d d^T)
  const auto shifted = [&](const RigidInertia& x) {
    const Eigen::Vector3d d = x.com - r.com;
    return Eigen::Matrix3d(
        x.inertia + x.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  r.inertia = shifted(a) + shifted(b);
  return r;
}

}  // namespace mmbench
