#include "metrics/metrics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "config/yaml_writer.h"
#include "scenario/provenance.h"

namespace mmbench {
namespace {

using Intervals = std::vector<std::pair<double, double>>;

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
};

// The windows of a scenario's task (docs/metrics.md), before any sample is counted.
struct Windows {
  Window force, sse, tracking, final, hold, run, drive;
};

Window Over(Intervals intervals) {
  Window w;
  for (const auto& [a, b] : intervals) {
    if (b > a) w.intervals.emplace_back(a, b);
  }
  return w;
}

// [from, to) minus the given intervals
Intervals Without(double from, double to, Intervals cuts) {
  std::sort(cuts.begin(), cuts.end());
  Intervals out;
  double at = from;
  for (const auto& [a, b] : cuts) {
    if (a > at) out.emplace_back(at, std::min(a, to));
    at = std::max(at, b);
    if (at >= to) break;
  }
  if (at < to) out.emplace_back(at, to);
  return out;
}

// the planned times of a force step inside motion/force mode, after contact_start
std::vector<size_t> ForceSteps(const TaskConfig& task) {
  std::vector<size_t> steps;
  for (size_t i = 0; i < task.force_times.size(); ++i) {
    const double t = task.force_times[i];
    if (t > task.contact_start && t < task.release_start) steps.push_back(i);
  }
  return steps;
}

Windows PlanWindows(const Scenario& s) {
  const TaskConfig& task = s.task;
  const MetricsConfig& m = s.metrics;
  Windows w;
  w.force = Over({{task.contact_start, task.release_start}});
  Intervals steady;
  for (size_t i = 0; i < task.force_times.size(); ++i) {
    const double end =
        i + 1 < task.force_times.size() ? task.force_times[i + 1] : task.release_start;
    const double begin = std::max(task.force_times[i], task.contact_start);
    if (end > begin) steady.emplace_back(end - m.steady_fraction * (end - begin), end);
  }
  w.sse = Over(steady);
  // the settling after contact start and after each force step inside the window, each after
  // the ramp to its level
  Intervals settling{{task.contact_start, task.contact_start + task.force_ramp + m.settling_time}};
  for (size_t i : ForceSteps(task)) {
    const double t = task.force_times[i];
    settling.emplace_back(t, t + task.force_ramp + m.settling_time);
  }
  w.tracking = Over(Without(task.contact_start, task.release_start, settling));
  w.final = Over({{task.release_end, s.duration}});
  w.hold = Over({{s.duration - m.final_window, s.duration}});
  w.run = Over({{0.0, s.duration}});
  w.drive = Over({{s.base.motion.start_time, s.duration}});
  return w;
}

// the times at which a run records a row until `horizon`: physics time accumulated as MuJoCo does
std::vector<double> SampleTimes(const Scenario& s, double horizon) {
  const long steps = std::lround(horizon / s.physics.timestep);
  const long every = std::lround(s.output.record_period / s.physics.timestep);
  std::vector<double> times;
  times.reserve(steps / every + 1);
  double t = 0.0;
  for (long k = 0, next = 0; k < steps; ++k) {
    if (k == next) {
      times.push_back(t);
      next += every;
    }
    t += s.physics.timestep;
  }
  return times;
}

// the rows of a complete run, carried on past the duration to the end of every window; those of
// the last timeline asked on this thread, kept for the next (a batch's runs share a timeline,
// and making it takes a loop over each of its physics steps)
const std::vector<double>& PlannedSampleTimes(const Scenario& s) {
  struct Timeline {
    double timestep = 0.0, record_period = 0.0, horizon = -1.0;
    std::vector<double> times;
  };
  thread_local Timeline last;
  const double horizon = std::max({s.duration, s.task.release_start, s.task.release_end});
  if (last.timestep != s.physics.timestep || last.record_period != s.output.record_period ||
      last.horizon != horizon) {
    last = {s.physics.timestep, s.output.record_period, horizon, SampleTimes(s, horizon)};
  }
  return last.times;
}

// how many of `times` (ascending) the window holds: the union of its intervals, each counted by
// bisection
long CountIn(const std::vector<double>& times, const Window& w) {
  Intervals merged;
  Intervals sorted = w.intervals;
  std::sort(sorted.begin(), sorted.end());
  for (const auto& [a, b] : sorted) {
    if (!merged.empty() && a <= merged.back().second) {
      merged.back().second = std::max(merged.back().second, b);
    } else {
      merged.emplace_back(a, b);
    }
  }
  long n = 0;
  for (const auto& [a, b] : merged) {
    const auto from = std::lower_bound(times.begin(), times.end(), a);
    n += std::max<long>(0, std::lower_bound(from, times.end(), b) - from);
  }
  return n;
}

std::vector<Window*> All(Windows& w) {
  return {&w.force, &w.sse, &w.tracking, &w.final, &w.hold, &w.run, &w.drive};
}

Metric Value(const Window& w, double min_coverage, double value) {
  return w.Coverage() >= min_coverage ? Metric(value) : std::nullopt;
}
Metric Rms(const Window& w, double min_coverage, const Stats& x) {
  return x.n ? Value(w, min_coverage, std::sqrt(x.sum_sq / x.n)) : std::nullopt;
}
Metric Mae(const Window& w, double min_coverage, const Stats& x) {
  return x.n ? Value(w, min_coverage, x.sum_abs / x.n) : std::nullopt;
}
Metric Mean(const Window& w, double min_coverage, const Stats& x) {
  return x.n ? Value(w, min_coverage, x.sum / x.n) : std::nullopt;
}
Metric Peak(const Window& w, double min_coverage, const Stats& x) {
  return x.n ? Value(w, min_coverage, x.peak) : std::nullopt;
}
Metric3 Rms3(const Window& w, double min_coverage, const std::array<Stats, 3>& x) {
  if (!Rms(w, min_coverage, x[0])) return std::nullopt;
  return Vec3{*Rms(w, min_coverage, x[0]), *Rms(w, min_coverage, x[1]),
              *Rms(w, min_coverage, x[2])};
}

// The force events of a run: its first contact and each planned step of the desired force, each
// scored to the end of its segment.
std::vector<ForceEvent> ForceEvents(const Timeseries& r, const Scenario& s,
                                    const std::vector<double>& planned, Metric* first_contact) {
  const TaskConfig& task = s.task;
  const size_t t = r.Column("t"), force = r.Column("wall_force"), force_d = r.Column("ref_fy");
  std::vector<double> boundaries;  // planned ends of the segments
  for (size_t i : ForceSteps(task)) boundaries.push_back(task.force_times[i]);
  boundaries.push_back(task.release_start);
  const auto segment_end = [&](double from) {
    for (double b : boundaries) {
      if (b > from) return b;
    }
    return from;
  };
  const auto level_at = [&](double time) {
    double level = 0.0;
    for (size_t i = 0; i < task.force_times.size() && task.force_times[i] <= time; ++i) {
      level = task.force_levels[i];
    }
    return level;
  };

  std::vector<ForceEvent> events;
  *first_contact = std::nullopt;
  for (size_t i = 0; i < r.rows(); ++i) {
    if (r.at(i, force) > 0.0) {
      *first_contact = r.at(i, t);
      break;
    }
  }
  if (*first_contact && **first_contact < task.release_start) {
    const double at = std::max(**first_contact, task.contact_start);
    events.push_back({"contact", **first_contact, level_at(at), segment_end(at), {}, {}});
  }
  for (size_t i : ForceSteps(task)) {
    const double at = task.force_times[i];
    events.push_back({"step", at, task.force_levels[i], segment_end(at), {}, {}});
  }

  for (ForceEvent& e : events) {
    const Window w = Over({{e.time, e.end}});
    const long expected = CountIn(planned, w);
    long samples = 0;
    double peak = 0.0, settled_at = e.time;
    bool settled = true;
    for (size_t i = 0; i < r.rows(); ++i) {
      const double ti = r.at(i, t);
      if (!w.Holds(ti)) continue;
      ++samples;
      peak = std::max(peak, r.at(i, force));
      settled = std::abs(r.at(i, force) - r.at(i, force_d)) <= s.metrics.settling_band;
      if (!settled) settled_at = i + 1 < r.rows() ? r.at(i + 1, t) : e.end;
    }
    if (expected == 0 || static_cast<double>(samples) / expected < s.metrics.min_coverage) continue;
    e.peak = peak;
    if (settled) e.settling_time = settled_at - e.time;
  }
  return events;
}

// `x` with 4 significant digits, for messages
std::string Short(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4g", x);
  return buffer;
}

// the checks of the scenario's metrics section; each one broken is a reason
void CheckHealth(const Timeseries& r, const Scenario& s, const Window& tracking, Health& h) {
  const MetricsConfig& m = s.metrics;
  const size_t force = r.Column("wall_force"), tau = r.Column("tau1"), qd = r.Column("qd1"),
               t = r.Column("t"), link = r.Column("wall_link_force"),
               depth = r.Column("wall_displacement");
  long saturated = 0, off_wall = 0, link_rows = 0;
  int fastest_joint = 0;
  double fastest_at = 0.0, peak_at = 0.0, link_at = 0.0, deepest_at = 0.0;
  for (size_t i = 0; i < r.rows(); ++i) {
    if (r.at(i, depth) > h.tool_penetration_peak) {
      h.tool_penetration_peak = r.at(i, depth);
      deepest_at = r.at(i, t);
    }
    link_rows += r.at(i, link) > 0.0;
    if (r.at(i, link) > h.link_force_peak) {
      h.link_force_peak = r.at(i, link);
      link_at = r.at(i, t);
    }
    bool at_limit = false;
    for (size_t j = 0; j < s.robot.torque_limits.size(); ++j) {
      at_limit = at_limit || std::abs(r.at(i, tau + j)) >= s.robot.torque_limits[j] * (1.0 - 1e-9);
      const double ratio = std::abs(r.at(i, qd + j)) / m.joint_speed_limits[j];
      if (ratio > h.speed_ratio) {
        h.speed_ratio = ratio;
        fastest_joint = static_cast<int>(j);
        fastest_at = r.at(i, t);
      }
    }
    saturated += at_limit;
    if (tracking.Holds(r.at(i, t))) {
      off_wall += r.at(i, force) <= 0.0;
      if (!h.tracking_force_peak || r.at(i, force) > *h.tracking_force_peak) {
        h.tracking_force_peak = r.at(i, force);
        peak_at = r.at(i, t);
      }
    }
  }
  h.saturation_time = saturated * s.output.record_period;
  h.contact_loss_time = off_wall * s.output.record_period;
  h.link_contact_time = link_rows * s.output.record_period;

  const double largest_desired =
      s.task.force_levels.empty()
          ? 0.0
          : *std::max_element(s.task.force_levels.begin(), s.task.force_levels.end());
  if (h.saturation_time > m.saturation_time) {
    h.reasons.push_back("joint torque at its limit for " + Short(h.saturation_time) +
                        " s, over metrics.saturation_time " + Short(m.saturation_time) + " s");
  }
  if (h.speed_ratio > 1.0) {
    h.reasons.push_back("joint " + std::to_string(fastest_joint + 1) + " at " +
                        Short(h.speed_ratio * m.joint_speed_limits[fastest_joint]) +
                        " rad/s at t = " + Short(fastest_at) + " s, over its rated " +
                        Short(m.joint_speed_limits[fastest_joint]) +
                        " rad/s (metrics.joint_speed_limits)");
  }
  if (largest_desired > 0.0 && h.contact_loss_time > m.contact_loss_time) {
    h.reasons.push_back("off the wall for " + Short(h.contact_loss_time) +
                        " s of the force segments, over metrics.contact_loss_time " +
                        Short(m.contact_loss_time) + " s");
  }
  if (largest_desired > 0.0 && h.tracking_force_peak &&
      *h.tracking_force_peak > m.force_peak_factor * largest_desired) {
    h.reasons.push_back("normal force " + Short(*h.tracking_force_peak) + " N at t = " +
                        Short(peak_at) + " s, over metrics.force_peak_factor x the largest " +
                        "desired force (" + Short(m.force_peak_factor * largest_desired) + " N)");
  }
  if (h.link_force_peak > m.link_wall_force) {
    h.reasons.push_back("a link of the arm on the wall with " + Short(h.link_force_peak) +
                        " N at t = " + Short(link_at) + " s (on it for " +
                        Short(h.link_contact_time) +
                        " s), a force the flange sensor does not measure, over "
                        "metrics.link_wall_force " +
                        Short(m.link_wall_force) + " N");
  }
  const double depth_limit = m.tool_penetration_limit * s.robot.tool_radius;
  if (h.tool_penetration_peak > depth_limit) {
    h.reasons.push_back("the tool " + Short(1e3 * h.tool_penetration_peak) +
                        " mm into the wall at t = " + Short(deepest_at) +
                        " s, beyond the contact law's range (metrics.tool_penetration_limit x "
                        "the tool's radius: " +
                        Short(1e3 * depth_limit) + " mm)");
  }
}

}  // namespace

double Window::Coverage() const {
  return expected > 0 ? std::min(1.0, static_cast<double>(samples) / expected) : 0.0;
}

bool Window::Holds(double t) const {
  for (const auto& [a, b] : intervals) {
    if (t >= a && t < b) return true;
  }
  return false;
}

RunMetrics ComputeMetrics(const Timeseries& r, const Scenario& s, const EpisodeResult& result) {
  RunMetrics out;
  out.status = result.status;
  out.realtime_factor = result.realtime_factor;
  const double c = s.metrics.min_coverage;
  const auto col = [&r](const std::string& name) { return r.Column(name); };
  const size_t t = col("t"), force = col("wall_force"), force_d = col("ref_fy");
  const std::array<size_t, 3> p = {col("tool_x"), col("tool_y"), col("tool_z")};
  const std::array<size_t, 3> p_d = {col("ref_x"), col("ref_y"), col("ref_z")};
  const size_t q = col("tool_qw"), q_d = col("ref_qw");
  const size_t tau = col("tau1"), base_y = col("base_y"), base_yaw = col("base_yaw"),
               base_vx = col("base_vx");

  const std::vector<double>& planned = PlannedSampleTimes(s);
  Windows w = PlanWindows(s);
  for (Window* x : All(w)) x->expected = CountIn(planned, *x);

  Stats f, sse, tracking, force_all, torque, lateral, yaw, speed, rot_wipe, rot_final;
  std::array<Stats, 3> wipe, final, hold;
  const double y0 = r.rows() ? r.at(0, base_y) : 0.0;
  for (size_t i = 0; i < r.rows(); ++i) {
    const double ti = r.at(i, t);
    const Eigen::Quaterniond R(r.at(i, q), r.at(i, q + 1), r.at(i, q + 2), r.at(i, q + 3));
    const Eigen::Quaterniond R_d(r.at(i, q_d), r.at(i, q_d + 1), r.at(i, q_d + 2),
                                 r.at(i, q_d + 3));
    const double rotation = R.angularDistance(R_d);
    const double e = r.at(i, force) - r.at(i, force_d);
    const bool wiping = w.force.Holds(ti), final_phase = w.final.Holds(ti);
    if (wiping) {
      f.Add(e);
      rot_wipe.Add(rotation);
      ++w.force.samples;
    }
    if (w.sse.Holds(ti)) {
      sse.Add(e);
      ++w.sse.samples;
    }
    if (w.tracking.Holds(ti)) {
      tracking.Add(e);
      ++w.tracking.samples;
    }
    if (final_phase) {
      rot_final.Add(rotation);
      ++w.final.samples;
    }
    const bool holding = w.hold.Holds(ti);
    w.hold.samples += holding;
    for (int k = 0; k < 3; ++k) {
      const double ek = r.at(i, p[k]) - r.at(i, p_d[k]);
      if (wiping) wipe[k].Add(ek);
      if (final_phase) final[k].Add(ek);
      if (holding) hold[k].Add(ek);
    }
    if (w.run.Holds(ti)) {
      ++w.run.samples;
      for (int j = 0; j < 6; ++j) torque.Add(r.at(i, tau + j));
      force_all.Add(r.at(i, force));
      lateral.Add(r.at(i, base_y) - y0);
      yaw.Add(r.at(i, base_yaw));
    }
    if (w.drive.Holds(ti)) {
      speed.Add(r.at(i, base_vx));
      ++w.drive.samples;
    }
  }
  out.force_window = w.force;
  out.sse_window = w.sse;
  out.tracking_window = w.tracking;
  out.final_window = w.final;
  out.hold_window = w.hold;
  out.run_window = w.run;
  out.drive_window = w.drive;

  out.force_rmse = Rms(w.force, c, f);
  out.force_mae = Mae(w.force, c, f);
  out.force_sse = Mean(w.sse, c, sse);
  out.force_peak = Peak(w.run, c, force_all);
  out.tracking_rmse = Rms(w.tracking, c, tracking);
  out.tracking_mae = Mae(w.tracking, c, tracking);
  out.events = ForceEvents(r, s, planned, &out.first_contact_time);
  out.wipe_rmse = Rms3(w.force, c, wipe);
  out.wipe_rmse_rotation = Rms(w.force, c, rot_wipe);
  out.final_rmse = Rms3(w.final, c, final);
  out.final_rmse_rotation = Rms(w.final, c, rot_final);
  if (Mean(w.hold, c, hold[0])) {
    const Vec3 e{*Mean(w.hold, c, hold[0]), *Mean(w.hold, c, hold[1]), *Mean(w.hold, c, hold[2])};
    out.steady_error = e;
    out.steady_error_norm = std::hypot(e[0], e[1], e[2]);
  }
  out.torque_peak = Peak(w.run, c, torque);
  out.torque_rms = Rms(w.run, c, torque);
  out.base_lateral_rms = Rms(w.run, c, lateral);
  out.base_yaw_rms = Rms(w.run, c, yaw);
  out.base_speed_mean = Mean(w.drive, c, speed);

  CheckHealth(r, s, w.tracking, out.health);
  if (out.status.ok() && !out.health.reasons.empty()) {
    out.status.state = "degraded";
    out.status.reason.clear();
    for (const std::string& why : out.health.reasons) {
      out.status.reason += (out.status.reason.empty() ? "" : "; ") + why;
    }
  }
  return out;
}

std::vector<std::string> WindowWarnings(const Scenario& s) {
  // a joint PD hold follows no task: its task's windows are null by design, not cut short
  if (s.control.controller == "joint_pd") return {};
  Windows w = PlanWindows(s);
  const std::vector<double> run = SampleTimes(s, s.duration);
  const std::vector<double>& planned = PlannedSampleTimes(s);
  const std::pair<const char*, Window*> named[] = {
      {"force RMSE, MAE and wipe RMSE (task.contact_start to task.release_start)", &w.force},
      {"force SSE (the steady part of each force segment)", &w.sse},
      {"force tracking RMSE and MAE (the force segments without their settling)", &w.tracking},
      {"final motion RMSE (from task.release_end)", &w.final},
      {"mean forward speed (from base.motion.start_time)", &w.drive}};
  std::vector<std::string> warnings;
  std::string unreached;
  for (const auto& [what, window] : named) {
    window->expected = CountIn(planned, *window);
    window->samples = CountIn(run, *window);
    if (window->samples == 0) {
      unreached += std::string(unreached.empty() ? "" : "; ") + what;
    } else if (window->Coverage() < s.metrics.min_coverage) {
      warnings.push_back("duration " + Short(s.duration) + " s covers " +
                         Short(100.0 * window->Coverage()) + " % of the window of " + what +
                         ", under metrics.min_coverage: null");
    }
  }
  if (!unreached.empty()) {
    warnings.insert(warnings.begin(), "duration " + Short(s.duration) +
                                          " s ends before the windows of these metrics, which " +
                                          "will be null: " + unreached);
  }
  return warnings;
}

namespace {

nlohmann::json Json(const Metric& m) { return m ? nlohmann::json(*m) : nlohmann::json(); }
nlohmann::json Json(const Metric3& m) { return m ? nlohmann::json(*m) : nlohmann::json(); }
Metric ReadMetric(const nlohmann::json& j) {
  return j.is_null() ? std::nullopt : Metric(j.get<double>());
}
Metric3 ReadMetric3(const nlohmann::json& j) {
  return j.is_null() ? std::nullopt : Metric3(j.get<Vec3>());
}

nlohmann::json Json(const Window& w) {
  nlohmann::json intervals = nlohmann::json::array();
  for (const auto& [a, b] : w.intervals) intervals.push_back({a, b});
  return {{"intervals", intervals},
          {"samples", w.samples},
          {"expected", w.expected},
          {"coverage", w.Coverage()}};
}
Window ReadWindow(const nlohmann::json& j) {
  Window w;
  for (const auto& i : j.at("intervals")) w.intervals.emplace_back(i.at(0), i.at(1));
  w.samples = j.at("samples");
  w.expected = j.at("expected");
  return w;
}

}  // namespace

nlohmann::json ToJson(const RunMetrics& m) {
  nlohmann::json status = {{"state", m.status.state}};
  if (m.status.stopped()) {
    status["time"] = m.status.time;
    status["reason"] = m.status.reason;
    if (m.status.time_limit > 0.0) status["time_limit"] = m.status.time_limit;
  }
  if (!m.health.reasons.empty()) status["reasons"] = m.health.reasons;
  nlohmann::json events = nlohmann::json::array();
  for (const ForceEvent& e : m.events) {
    events.push_back({{"kind", e.kind},
                      {"time", e.time},
                      {"desired", e.desired},
                      {"end", e.end},
                      {"peak", Json(e.peak)},
                      {"settling_time", Json(e.settling_time)}});
  }
  return {{"status", status},
          {"force",
           {{"rmse", Json(m.force_rmse)},
            {"mae", Json(m.force_mae)},
            {"window", Json(m.force_window)},
            {"sse", Json(m.force_sse)},
            {"sse_window", Json(m.sse_window)},
            {"peak", Json(m.force_peak)},
            {"tracking_rmse", Json(m.tracking_rmse)},
            {"tracking_mae", Json(m.tracking_mae)},
            {"tracking_window", Json(m.tracking_window)}}},
          {"impact", {{"first_contact_time", Json(m.first_contact_time)}, {"events", events}}},
          {"motion",
           {{"wipe_rmse_xyz", Json(m.wipe_rmse)},
            {"wipe_rmse_rotation", Json(m.wipe_rmse_rotation)},
            {"final_rmse_xyz", Json(m.final_rmse)},
            {"final_rmse_rotation", Json(m.final_rmse_rotation)},
            {"final_window", Json(m.final_window)},
            {"steady_error_xyz", Json(m.steady_error)},
            {"steady_error_norm", Json(m.steady_error_norm)},
            {"hold_window", Json(m.hold_window)}}},
          {"torque", {{"peak", Json(m.torque_peak)}, {"rms", Json(m.torque_rms)}}},
          {"base",
           {{"lateral_rms", Json(m.base_lateral_rms)},
            {"yaw_rms", Json(m.base_yaw_rms)},
            {"speed_mean", Json(m.base_speed_mean)},
            {"drive_window", Json(m.drive_window)}}},
          {"run_window", Json(m.run_window)},
          {"health",
           {{"saturation_time", m.health.saturation_time},
            {"speed_ratio", m.health.speed_ratio},
            {"contact_loss_time", m.health.contact_loss_time},
            {"tracking_force_peak", Json(m.health.tracking_force_peak)},
            {"link_contact_time", m.health.link_contact_time},
            {"link_force_peak", m.health.link_force_peak},
            {"tool_penetration_peak", m.health.tool_penetration_peak}}}};
}

nlohmann::json TimingJson(const RunMetrics& m) { return {{"realtime_factor", m.realtime_factor}}; }

nlohmann::json MetricsFileJson(const RunMetrics& m, const Scenario& s) {
  nlohmann::json j = ToJson(m);
  j["provenance"] = ProvenanceJson(s);
  j["timing"] = TimingJson(m);
  return j;
}

RunMetrics MetricsFromJson(const nlohmann::json& j) {
  RunMetrics m;
  const auto& status = j.at("status");
  m.status.state = status.at("state").get<std::string>();
  if (m.status.stopped()) {
    m.status.time = status.at("time").get<double>();
    m.status.reason = status.at("reason").get<std::string>();
    m.status.time_limit = status.value("time_limit", 0.0);
  }
  if (status.contains("reasons")) {
    m.health.reasons = status.at("reasons").get<std::vector<std::string>>();
    for (const std::string& why : m.health.reasons) {
      m.status.reason += (m.status.reason.empty() ? "" : "; ") + why;
    }
  }
  const auto& f = j.at("force");
  m.force_rmse = ReadMetric(f.at("rmse"));
  m.force_mae = ReadMetric(f.at("mae"));
  m.force_window = ReadWindow(f.at("window"));
  m.force_sse = ReadMetric(f.at("sse"));
  m.sse_window = ReadWindow(f.at("sse_window"));
  m.force_peak = ReadMetric(f.at("peak"));
  m.tracking_rmse = ReadMetric(f.at("tracking_rmse"));
  m.tracking_mae = ReadMetric(f.at("tracking_mae"));
  m.tracking_window = ReadWindow(f.at("tracking_window"));
  const auto& impact = j.at("impact");
  m.first_contact_time = ReadMetric(impact.at("first_contact_time"));
  for (const auto& e : impact.at("events")) {
    m.events.push_back({e.at("kind"), e.at("time"), e.at("desired"), e.at("end"),
                        ReadMetric(e.at("peak")), ReadMetric(e.at("settling_time"))});
  }
  const auto& mo = j.at("motion");
  m.wipe_rmse = ReadMetric3(mo.at("wipe_rmse_xyz"));
  m.wipe_rmse_rotation = ReadMetric(mo.at("wipe_rmse_rotation"));
  m.final_rmse = ReadMetric3(mo.at("final_rmse_xyz"));
  m.final_rmse_rotation = ReadMetric(mo.at("final_rmse_rotation"));
  m.final_window = ReadWindow(mo.at("final_window"));
  m.steady_error = ReadMetric3(mo.at("steady_error_xyz"));
  m.steady_error_norm = ReadMetric(mo.at("steady_error_norm"));
  m.hold_window = ReadWindow(mo.at("hold_window"));
  m.torque_peak = ReadMetric(j.at("torque").at("peak"));
  m.torque_rms = ReadMetric(j.at("torque").at("rms"));
  const auto& b = j.at("base");
  m.base_lateral_rms = ReadMetric(b.at("lateral_rms"));
  m.base_yaw_rms = ReadMetric(b.at("yaw_rms"));
  m.base_speed_mean = ReadMetric(b.at("speed_mean"));
  m.drive_window = ReadWindow(b.at("drive_window"));
  m.run_window = ReadWindow(j.at("run_window"));
  const auto& h = j.at("health");
  m.health.saturation_time = h.at("saturation_time");
  m.health.speed_ratio = h.at("speed_ratio");
  m.health.contact_loss_time = h.at("contact_loss_time");
  m.health.tracking_force_peak = ReadMetric(h.at("tracking_force_peak"));
  m.health.link_contact_time = h.at("link_contact_time");
  m.health.link_force_peak = h.at("link_force_peak");
  m.health.tool_penetration_peak = h.at("tool_penetration_peak");
  return m;
}

}  // namespace mmbench
