// A run's scores, computed from its recorded time series (definitions: docs/metrics.md).
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>

#include "record/timeseries.h"
#include "scenario/scenario.h"
#include "sim/episode.h"

namespace mmbench {

using Vec3 = std::array<double, 3>;

struct RunMetrics {
  RunStatus status;
  // force tracking in motion/force mode: the wall's normal force against the desired one (N)
  double force_rmse = 0.0, force_mae = 0.0, force_sse = 0.0, force_peak = 0.0;
  // motion tracking, tool position per axis of {I} (m) and orientation angle (rad), RMS
  Vec3 wipe_rmse{};  // while wiping (motion/force mode)
  double wipe_rmse_rotation = 0.0;
  Vec3 final_rmse{};  // in the final full-motion phase
  double final_rmse_rotation = 0.0;
  Vec3 steady_error{};  // mean position error over the run's last metrics.final_window (m)
  double steady_error_norm = 0.0;
  // actuation and base motion
  double torque_peak = 0.0, torque_rms = 0.0;  // over every joint (N m)
  double base_lateral_rms = 0.0;               // base y off its start (m)
  double base_yaw_rms = 0.0;                   // rad
  double base_speed_mean = 0.0;                // mean forward speed while driving (m/s)
  double realtime_factor = 0.0;
};

// Scores a run; the phase windows come from the scenario's task and metrics sections.
RunMetrics ComputeMetrics(const Timeseries& record, const Scenario& scenario,
                          const EpisodeResult& result);

nlohmann::json ToJson(const RunMetrics& metrics);
RunMetrics MetricsFromJson(const nlohmann::json& json);

}  // namespace mmbench
