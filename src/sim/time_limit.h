// A run's optional wall-clock limit (`--time-limit SECONDS` of run, ablation and sweep; the Python
// module's time_limit): an episode still running that long after it began ends "failed" at its
// next control tick, the reason naming the limit and its status holding it (RunStatus::
// time_limit). The limit is no part of a scenario: it changes no number of a run that finishes,
// and a resumed ablation or sweep runs again every run that a limit stopped (FinishedRun,
// batch/batch.h). Process-wide, as the stop request: set before the runs start.
#pragma once

#include <chrono>
#include <optional>
#include <string>

namespace mmbench {

using Deadline = std::chrono::steady_clock::time_point;

// The limits accepted, in seconds.
constexpr double kMinTimeLimit = 0.001;
constexpr double kMaxTimeLimit = 1e9;

// The limit of the episodes that begin after, in seconds; 0 for none (the default).
void SetTimeLimit(double seconds) noexcept;
double TimeLimit() noexcept;

// While alive, the limit is `seconds` (none when nullopt); the limit before is put back after.
class TimeLimitScope {
 public:
  explicit TimeLimitScope(std::optional<double> seconds);
  ~TimeLimitScope();
  TimeLimitScope(const TimeLimitScope&) = delete;
  TimeLimitScope& operator=(const TimeLimitScope&) = delete;

 private:
  double before_;
};

// The refusal (InputError naming `option`) of a limit that is not a number from kMinTimeLimit to
// kMaxTimeLimit.
void CheckTimeLimit(double seconds, const std::string& option);

// "wall-clock limit of 5 s reached at t = 3.2 s"
std::string TimeLimitReason(double limit, double t);

// The deadline of the episode living on this thread, while it lives: its beginning plus the
// limit of then. None without a limit (or an episode).
class EpisodeDeadline {
 public:
  EpisodeDeadline();
  ~EpisodeDeadline();
  EpisodeDeadline(const EpisodeDeadline&) = delete;
  EpisodeDeadline& operator=(const EpisodeDeadline&) = delete;
  double limit() const { return limit_; }
  bool Passed() const;  // a clock read

 private:
  double limit_;
  Deadline at_;
  std::optional<Deadline> outer_;  // an episode's living on the thread before (nested)
};

// The deadline of the episode living on this thread, if it has one.
std::optional<Deadline> ThisThreadsDeadline() noexcept;

}  // namespace mmbench
