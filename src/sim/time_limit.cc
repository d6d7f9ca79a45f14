#include "sim/time_limit.h"

#include <atomic>
#include <cmath>
#include <sstream>

#include "config/problems.h"

namespace mmbench {
namespace {

std::atomic<double> limit{0.0};
thread_local std::optional<Deadline> this_threads_deadline;

std::string Seconds(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

}  // namespace

void SetTimeLimit(double seconds) noexcept { limit.store(seconds); }
double TimeLimit() noexcept { return limit.load(); }

TimeLimitScope::TimeLimitScope(std::optional<double> seconds) : before_(TimeLimit()) {
  SetTimeLimit(seconds.value_or(0.0));
}
TimeLimitScope::~TimeLimitScope() { SetTimeLimit(before_); }

void CheckTimeLimit(double seconds, const std::string& option) {
  if (!(seconds >= kMinTimeLimit && seconds <= kMaxTimeLimit)) {  // NaN fails both
    throw InputError({option, 0, 0}, "",
                     "must be a number of seconds from " + Seconds(kMinTimeLimit) + " to " +
                         Seconds(kMaxTimeLimit) + ", got " + Seconds(seconds));
  }
}

std::string TimeLimitReason(double limit, double t) {
  return "wall-clock limit of " + Seconds(limit) + " s reached at t = " + Seconds(t) + " s";
}

EpisodeDeadline::EpisodeDeadline()
    : limit_(TimeLimit()),
      at_(std::chrono::steady_clock::now() +
          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
              std::chrono::duration<double>(limit_))),
      outer_(this_threads_deadline) {
  if (limit_ > 0.0) this_threads_deadline = at_;
}

EpisodeDeadline::~EpisodeDeadline() { this_threads_deadline = outer_; }

bool EpisodeDeadline::Passed() const {
  return limit_ > 0.0 && std::chrono::steady_clock::now() >= at_;
}

std::optional<Deadline> ThisThreadsDeadline() noexcept { return this_threads_deadline; }

}  // namespace mmbench
