#include "support/synthetic_ablation.h"

namespace mmbench::testing {

Ablation Synthetic(double c1_high_rmse, bool diverge_c2) {
  Ablation a;
  a.scenarios = {"low_dynamic", "high_dynamic"};
  a.controllers = {"C4", "C3", "C2", "C1"};
  const auto add = [&a](const char* s, const char* c, int seed, double rmse, double mae, double sse,
                        bool ok = true) {
    AblationRun r{s, c, static_cast<std::uint64_t>(seed), {}, 0.0};
    r.metrics.force_rmse = rmse;
    r.metrics.force_mae = mae;
    r.metrics.force_sse = sse;
    if (!ok) r.metrics.status = {"diverged", 31.5, "non-finite position"};
    a.runs.push_back(r);
  };
  a.provenance = "mmbench test provenance";
  for (int seed = 1; seed <= 2; ++seed) {
    const double jitter = seed == 1 ? -0.01 : 0.01;
    add("low_dynamic", "C4", seed, 2.76 + jitter, 2.50, 2.50);
    add("low_dynamic", "C3", seed, 1.70 + jitter, 1.34, 0.05);
    add("low_dynamic", "C2", seed, 1.67 + jitter, 1.30, 0.06);
    add("low_dynamic", "C1", seed, 1.69 + jitter, 1.33, 0.05);
    add("high_dynamic", "C4", seed, 2.80 + jitter, 2.30, 2.13);
    add("high_dynamic", "C3", seed, 2.08 + jitter, 1.67, 0.24);
    add("high_dynamic", "C2", seed, 2.00 + jitter, 1.60, 0.23, !(diverge_c2 && seed == 2));
    add("high_dynamic", "C1", seed, c1_high_rmse + jitter, 1.42, -0.15);
  }
  return a;
}

}  // namespace mmbench::testing
