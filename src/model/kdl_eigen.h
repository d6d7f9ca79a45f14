// Orocos KDL types as Eigen ones, and a pose back.
#pragma once

#include <Eigen/Geometry>
#include <kdl/frames.hpp>
#include <kdl/rotationalinertia.hpp>

namespace mmbench {

inline Eigen::Vector3d ToEigen(const KDL::Vector& v) { return {v.x(), v.y(), v.z()}; }

inline Eigen::Isometry3d ToEigen(const KDL::Frame& f) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = ToEigen(f.p);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = f.M(r, c);
  }
  return X;
}

inline KDL::Frame ToKdl(const Eigen::Isometry3d& X) {
  KDL::Frame f;
  for (int r = 0; r < 3; ++r) {
    f.p(r) = X.translation()(r);
    for (int c = 0; c < 3; ++c) f.M(r, c) = X.linear()(r, c);
  }
  return f;
}

inline Eigen::Matrix3d ToEigen(const KDL::RotationalInertia& I) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out(r, c) = I.data[3 * r + c];
  }
  return out;
}

}  // namespace mmbench
