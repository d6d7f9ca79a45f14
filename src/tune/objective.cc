#include "tune/objective.h"

#include <algorithm>

namespace mmbench {

Score ScoreRuns(const std::vector<RunMetrics>& runs, const ObjectiveOptions& options) {
  Score s;
  double sum = 0.0;
  for (const RunMetrics& m : runs) {
    const bool scored = !m.status.stopped() && m.force_rmse.has_value();
    const double rmse = scored ? std::min(*m.force_rmse, kForceRmseCap) : kForceRmseCap;
    if (!scored) {
      ++s.lost;
      sum += kForceRmseCap + options.penalty;
    } else if (m.status.ok()) {
      ++s.ok;
      sum += rmse;
    } else {
      ++s.degraded;
      sum += rmse + options.penalty;
    }
  }
  s.objective = runs.empty() ? 0.0 : sum / static_cast<double>(runs.size());
  return s;
}

}  // namespace mmbench
