#include "view/replay_playback.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "config/problems.h"

namespace mmbench {

ReplayPlayback::ReplayPlayback(const Scene& scene, Timeseries series, const std::string& file)
    : scene_(scene),
      series_(std::move(series)),
      d_(mj_makeData(scene.model())),
      t_(series_.Column("t")),
      wall_force_(series_.Column("wall_force")),
      ref_fy_(series_.Column("ref_fy")),
      ref_kfy_(series_.Column("ref_kfy")) {
  const mjModel* m = scene.model();
  const SceneIndex& x = scene.index();
  // every position coordinate must come from the series: the base's three and the arm's
  std::vector<bool> held(m->nq, false);
  for (int a : x.base_qpos) held[a] = true;
  for (int a : x.arm_qpos) held[a] = true;
  const int missing = static_cast<int>(std::count(held.begin(), held.end(), false));
  if (missing > 0 || series_.rows() == 0) {
    mj_deleteData(d_);
    throw InputError({file, 0, 0}, "timeseries.csv",
                     series_.rows() == 0
                         ? "has no rows to replay"
                         : "the scene has " + std::to_string(missing) +
                               " position coordinates besides the base's and the arm's, which "
                               "the time series does not hold");
  }
  const char* base[] = {"x", "y", "yaw"};
  const char* twist[] = {"vx", "vy", "wz"};
  for (int k = 0; k < 3; ++k) {
    base_pose_[k] = series_.Column(std::string("base_") + base[k]);
    base_twist_[k] = series_.Column(std::string("base_") + twist[k]);
    ref_p_[k] = series_.Column(std::string("ref_") + "xyz"[k]);
  }
  for (int i = 0; i < x.arm_joints(); ++i) {
    q_.push_back(series_.Column("q" + std::to_string(i + 1)));
    qd_.push_back(series_.Column("qd" + std::to_string(i + 1)));
  }
  const char* wrench[] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  for (int k = 0; k < 6; ++k) flange_[k] = series_.Column(std::string("flange_") + wrench[k]);
  const char* quat[] = {"qw", "qx", "qy", "qz"};
  for (int k = 0; k < 4; ++k) ref_q_[k] = series_.Column(std::string("ref_") + quat[k]);
  Show(0);
}

ReplayPlayback::~ReplayPlayback() { mj_deleteData(d_); }

double ReplayPlayback::wall_force() const { return series_.at(row_, wall_force_); }

double ReplayPlayback::step() const {
  const size_t n = series_.rows();
  return n > 1 ? (series_.at(n - 1, t_) - series_.at(0, t_)) / static_cast<double>(n - 1) : 0.0;
}

void ReplayPlayback::Seek(double t) {
  // the first row at or after t, rounding aside
  const double tolerance = 1e-6 * scene_.model()->opt.timestep;
  size_t lo = 0, hi = series_.rows() - 1;
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (series_.at(mid, t_) < t - tolerance) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  Show(lo);
}

void ReplayPlayback::Show(size_t row) {
  const mjModel* m = scene_.model();
  const SceneIndex& x = scene_.index();
  row_ = row;
  const auto at = [&](size_t column) { return series_.at(row, column); };
  mj_resetData(m, d_);
  d_->time = at(t_);
  for (int k = 0; k < 3; ++k) {
    d_->qpos[x.base_qpos[k]] = at(base_pose_[k]);
    d_->qvel[x.base_dof[k]] = at(base_twist_[k]);
  }
  for (int i = 0; i < x.arm_joints(); ++i) {
    d_->qpos[x.arm_qpos[i]] = at(q_[i]);
    d_->qvel[x.arm_dof[i]] = at(qd_[i]);
  }
  mj_forward(m, d_);
  // the flange sensor as recorded (mj_forward's would lack the controls and the wall)
  for (int k = 0; k < 3; ++k) {
    d_->sensordata[x.flange_force + k] = at(flange_[k]);
    d_->sensordata[x.flange_torque + k] = at(flange_[3 + k]);
  }
  reference_ = TaskReference();
  for (int k = 0; k < 3; ++k) reference_.p(k) = at(ref_p_[k]);
  reference_.R = Eigen::Quaterniond(at(ref_q_[0]), at(ref_q_[1]), at(ref_q_[2]), at(ref_q_[3]))
                     .normalized()
                     .toRotationMatrix();
  reference_.f(1) = at(ref_fy_);
  reference_.K_f(1) = at(ref_kfy_);
}

std::string ReplayPlayback::Status() const {
  char text[64];
  std::snprintf(text, sizeof(text), "replay, row %zu of %zu", row_ + 1, series_.rows());
  return text;
}

}  // namespace mmbench
