// Test support: pressing the wall in closed loop. A reference from the start pose to a target
// on the wall, pressing with a force under a force gain, and an observer of the wall's normal
// force on the tool.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "sim/episode.h"

namespace mmbench::testing {

// from the start pose to `target` in `time` by a quintic (at rest at both ends), pressing with
// `force` along +y (into the wall) under the force gain `K_f` on y from `force_from` on
class Press final : public ReferenceSource {
 public:
  Press(const Eigen::Isometry3d& X0, const Eigen::Vector3d& target, double time, double force,
        double K_f, double force_from = 0.0)
      : X0_(X0), target_(target), time_(time), force_(force), K_f_(K_f), from_(force_from) {}
  void At(double t, TaskReference& out) const override {
    const double r = std::min(t / time_, 1.0);
    const double s = r * r * r * (10.0 - 15.0 * r + 6.0 * r * r);
    const double ds = 30.0 * r * r * (1.0 - r) * (1.0 - r) / time_;
    const double dds = 60.0 * r * (1.0 - r) * (1.0 - 2.0 * r) / (time_ * time_);
    const Eigen::Vector3d delta = target_ - X0_.translation();
    out = TaskReference();
    out.R = X0_.linear();
    out.p = X0_.translation() + s * delta;
    out.V.head<3>() = ds * delta;
    out.A.head<3>() = dds * delta;
    if (t < from_) return;
    out.f(1) = force_;
    out.K_f(1) = K_f_;
  }

 private:
  Eigen::Isometry3d X0_;
  Eigen::Vector3d target_;
  double time_, force_, K_f_, from_;
};

// the wall's normal force on body `body` from time `from` on: its mean and smallest sample
struct WallForce final : EpisodeObserver {
  WallForce(int body, double from) : body(body), from(from) {}
  void OnStep(const mjData* d, const TaskReference&) override {
    if (d->time < from) return;
    const double normal = -d->xfrc_applied[6 * body + 1];  // the wall pushes along -y
    sum += normal;
    least = std::min(least, normal);
    ++n;
  }
  double Mean() const { return sum / n; }
  int body;
  double from;
  double sum = 0.0, least = 1e9;
  long n = 0;
};

}  // namespace mmbench::testing
