#include "metrics/metrics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

namespace mmbench {
namespace {

// running sums of one signal over a window
struct Stats {
  double sum = 0.0, sum_abs = 0.0, sum_sq = 0.0, peak = 0.0;
  long n = 0;
  void Add(double x) {
    sum += x;
    sum_abs += std::abs(x);
    sum_sq += x * x;
    peak = std::max(peak, std::abs(x));
    ++n;
  }
  double Mean() const { return n ? sum / n : 0.0; }
  double Mae() const { return n ? sum_abs / n : 0.0; }
  double Rms() const { return n ? std::sqrt(sum_sq / n) : 0.0; }
};

}  // namespace

RunMetrics ComputeMetrics(const Timeseries& r, const Scenario& s, const EpisodeResult& result) {
  RunMetrics out;
  out.status = result.status;
  out.realtime_factor = result.realtime_factor;
  const TaskConfig& task = s.task;
  const auto col = [&r](const std::string& name) { return r.Column(name); };
  const size_t t = col("t"), force = col("wall_force"), force_d = col("ref_fy");
  const std::array<size_t, 3> p = {col("tool_x"), col("tool_y"), col("tool_z")};
  const std::array<size_t, 3> p_d = {col("ref_x"), col("ref_y"), col("ref_z")};
  const size_t q = col("tool_qw"), q_d = col("ref_qw");
  const size_t tau = col("tau1"), base_y = col("base_y"), base_yaw = col("base_yaw"),
               base_vx = col("base_vx");

  // the steady part of each constant-force segment
  std::vector<std::pair<double, double>> steady;
  for (size_t i = 0; i < task.force_times.size(); ++i) {
    const double end =
        i + 1 < task.force_times.size() ? task.force_times[i + 1] : task.release_start;
    const double begin = std::max(task.force_times[i], task.contact_start);
    if (end > begin) steady.emplace_back(end - s.metrics.steady_fraction * (end - begin), end);
  }
  const double t_end = r.rows() ? r.at(r.rows() - 1, t) : 0.0;

  Stats f, sse, torque, lateral, yaw, speed, rot_wipe, rot_final;
  std::array<Stats, 3> wipe, final, hold;
  const double y0 = r.rows() ? r.at(0, base_y) : 0.0;
  for (size_t i = 0; i < r.rows(); ++i) {
    const double ti = r.at(i, t);
    const Eigen::Quaterniond R(r.at(i, q), r.at(i, q + 1), r.at(i, q + 2), r.at(i, q + 3));
    const Eigen::Quaterniond R_d(r.at(i, q_d), r.at(i, q_d + 1), r.at(i, q_d + 2),
                                 r.at(i, q_d + 3));
    const double rotation = R.angularDistance(R_d);
    const bool wiping = ti >= task.contact_start && ti < task.release_start;
    const bool final_phase = ti >= task.release_end;
    if (wiping) {
      const double e = r.at(i, force) - r.at(i, force_d);
      f.Add(e);
      for (const auto& [a, b] : steady) {
        if (ti >= a && ti < b) sse.Add(e);
      }
      rot_wipe.Add(rotation);
    }
    if (final_phase) rot_final.Add(rotation);
    for (int k = 0; k < 3; ++k) {
      const double e = r.at(i, p[k]) - r.at(i, p_d[k]);
      if (wiping) wipe[k].Add(e);
      if (final_phase) final[k].Add(e);
      if (ti >= t_end - s.metrics.final_window) hold[k].Add(e);
    }
    for (int j = 0; j < 6; ++j) torque.Add(r.at(i, tau + j));
    out.force_peak = std::max(out.force_peak, r.at(i, force));
    lateral.Add(r.at(i, base_y) - y0);
    yaw.Add(r.at(i, base_yaw));
    if (ti >= s.base.motion.start_time) speed.Add(r.at(i, base_vx));
  }
  out.force_rmse = f.Rms();
  out.force_mae = f.Mae();
  out.force_sse = sse.Mean();
  for (int k = 0; k < 3; ++k) {
    out.wipe_rmse[k] = wipe[k].Rms();
    out.final_rmse[k] = final[k].Rms();
    out.steady_error[k] = hold[k].Mean();
  }
  out.wipe_rmse_rotation = rot_wipe.Rms();
  out.final_rmse_rotation = rot_final.Rms();
  out.steady_error_norm = std::hypot(out.steady_error[0], out.steady_error[1], out.steady_error[2]);
  out.torque_peak = torque.peak;
  out.torque_rms = torque.Rms();
  out.base_lateral_rms = lateral.Rms();
  out.base_yaw_rms = yaw.Rms();
  out.base_speed_mean = speed.Mean();
  return out;
}

nlohmann::json ToJson(const RunMetrics& m) {
  nlohmann::json status = {{"state", m.status.state}};
  if (!m.status.ok()) {
    status["time"] = m.status.time;
    status["reason"] = m.status.reason;
  }
  return {{"status", status},
          {"force",
           {{"rmse", m.force_rmse},
            {"mae", m.force_mae},
            {"sse", m.force_sse},
            {"peak", m.force_peak}}},
          {"motion",
           {{"wipe_rmse_xyz", m.wipe_rmse},
            {"wipe_rmse_rotation", m.wipe_rmse_rotation},
            {"final_rmse_xyz", m.final_rmse},
            {"final_rmse_rotation", m.final_rmse_rotation},
            {"steady_error_xyz", m.steady_error},
            {"steady_error_norm", m.steady_error_norm}}},
          {"torque", {{"peak", m.torque_peak}, {"rms", m.torque_rms}}},
          {"base",
           {{"lateral_rms", m.base_lateral_rms},
            {"yaw_rms", m.base_yaw_rms},
            {"speed_mean", m.base_speed_mean}}},
          {"realtime_factor", m.realtime_factor}};
}

RunMetrics MetricsFromJson(const nlohmann::json& j) {
  RunMetrics m;
  m.status.state = j.at("status").at("state").get<std::string>();
  if (!m.status.ok()) {
    m.status.time = j.at("status").at("time").get<double>();
    m.status.reason = j.at("status").at("reason").get<std::string>();
  }
  const auto& f = j.at("force");
  m.force_rmse = f.at("rmse");
  m.force_mae = f.at("mae");
  m.force_sse = f.at("sse");
  m.force_peak = f.at("peak");
  const auto& mo = j.at("motion");
  m.wipe_rmse = mo.at("wipe_rmse_xyz").get<Vec3>();
  m.wipe_rmse_rotation = mo.at("wipe_rmse_rotation");
  m.final_rmse = mo.at("final_rmse_xyz").get<Vec3>();
  m.final_rmse_rotation = mo.at("final_rmse_rotation");
  m.steady_error = mo.at("steady_error_xyz").get<Vec3>();
  m.steady_error_norm = mo.at("steady_error_norm");
  m.torque_peak = j.at("torque").at("peak");
  m.torque_rms = j.at("torque").at("rms");
  m.base_lateral_rms = j.at("base").at("lateral_rms");
  m.base_yaw_rms = j.at("base").at("yaw_rms");
  m.base_speed_mean = j.at("base").at("speed_mean");
  m.realtime_factor = j.at("realtime_factor");
  return m;
}

}  // namespace mmbench
