// Paired differences between an ablation's controllers, seed by seed: on one seed every
// controller meets the same base motion and sensor noise, so the difference A - B on that seed
// removes most of the spread between seeds. Per scenario, metric and pair: the mean difference,
// its 95 % interval (Student's t), the sign test, and the number of seeds a paired t-test
// (two-sided 5 % level, 80 % power) would need to detect a difference of 5 % of B's mean.
// A seed on which either run diverged or lacks the metric is counted, never paired.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "batch/ablation.h"

namespace mmbench {

struct PairedDifference {
  std::string scenario, metric, a, b;  // metric: "rmse" or "mae" of the normal force
  int pairs = 0;                       // seeds with both values
  int diverged_a = 0, diverged_b = 0;  // seeds on which A, B diverged
  int missing = 0;                     // seeds left out with a null metric (neither diverged)
  std::optional<double> mean, ci95;    // mean of A - B and the half-width of its interval
  std::optional<double> mean_b;        // B's mean over the paired seeds
  int a_lower = 0, ties = 0;           // pairs with A < B, A == B
  std::optional<double> sign_p;        // two-sided sign test over the pairs that differ
  std::optional<int> seeds_for_5pct;   // seeds a paired t-test needs for 5 % of mean_b (>= 2)
};

// The two-sided p-value of k successes in n fair trials (the sign test).
double SignTestP(int k, int n);

// The default baselines: C2 and C4 where the ablation has them, else its first controller.
std::vector<std::string> DefaultBaselines(const std::vector<std::string>& controllers);

// Every controller against every baseline (itself left out), per scenario and metric, in
// the ablation's order.
std::vector<PairedDifference> PairedDifferences(const Ablation& a,
                                                const std::vector<std::string>& baselines);

std::string PairedMarkdown(const Ablation& a, const std::vector<PairedDifference>& rows);
std::string PairedCsv(const std::vector<PairedDifference>& rows);

}  // namespace mmbench
