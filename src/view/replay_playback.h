// A recorded run replayed from its time series, without simulating: each row's base pose and
// joint positions (and rates) set as the state, and MuJoCo's forward stages computed.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "record/timeseries.h"
#include "scene/scene.h"
#include "view/playback.h"

namespace mmbench {

class ReplayPlayback : public Playback {
 public:
  // The rows of `series` (from `file`, named in messages) on `scene` (which must outlive this).
  // Throws InputError naming the file when it has no rows, or when the scene has positions that
  // the series does not hold.
  ReplayPlayback(const Scene& scene, Timeseries series, const std::string& file);
  ~ReplayPlayback() override;

  const mjData* data() const override { return d_; }
  const TaskReference& reference() const override { return reference_; }
  double wall_force() const override;
  void Seek(double t) override;
  double step() const override;
  bool AtEnd() const override { return row_ + 1 >= series_.rows(); }
  void Restart() override { Show(0); }
  bool CanGoBack() const override { return true; }
  std::string Status() const override;

 private:
  void Show(size_t row);  // sets the state of `row`

  const Scene& scene_;
  Timeseries series_;
  mjData* d_;
  TaskReference reference_;
  size_t row_ = 0;
  // columns: time; base pose and twist; q and qd; the flange F/T; the reference; the wall force
  size_t t_, wall_force_;
  std::array<size_t, 3> base_pose_{}, base_twist_{};
  std::vector<size_t> q_, qd_;
  std::array<size_t, 6> flange_{};
  std::array<size_t, 3> ref_p_{};
  std::array<size_t, 4> ref_q_{};
  size_t ref_fy_, ref_kfy_;
};

}  // namespace mmbench
