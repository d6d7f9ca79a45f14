// Paired comparisons between an ablation's controllers, seed by seed: on one seed every
// controller meets the same base motion and sensor noise, so comparing A and B on that seed
// removes most of the spread between seeds. Every seed both ran counts: on each, A is better
// when its metric is lower, or when it finished and B did not (B diverged, failed or has no
// value of the metric); neither is when both failed or their values are equal. Over those
// outcomes: the sign test and the Wilcoxon signed-rank test (a failure ranked worse than any
// finished run), Holm-adjusted over the rows of one table. Beside them, over the seeds both
// finished: the mean difference, its 95 % interval (Student's t), and the seeds a paired t-test
// (5 % level, 80 % power, noncentral t) needs to detect 5 % of B's mean. A comparison in which
// either controller finished fewer than half of the seeds is not ranked.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "batch/ablation.h"

namespace mmbench {

struct PairedDifference {
  std::string scenario, metric, a, b;  // metric: "rmse" or "mae" of the normal force
  int seeds = 0;                       // seeds both ran
  int finished_a = 0, finished_b = 0;  // of them, those whose run finished with the metric
  int diverged_a = 0, diverged_b = 0;  // of them, those whose run diverged or failed
  int a_better = 0, b_better = 0, ties = 0;  // the outcomes of the seeds
  std::optional<double> sign_p;              // two-sided, over the seeds with a better one
  std::optional<double> wilcoxon_p;          // two-sided, failures ranked worst
  std::optional<double> holm_p;              // wilcoxon_p, Holm-adjusted over the table's rows
  bool ranked = false;  // both finished at least half of the seeds
  // over the seeds both finished
  int pairs = 0;
  std::optional<double> mean, ci95;   // mean of A - B and the half-width of its interval
  std::optional<double> mean_b;       // B's mean over those seeds
  std::optional<int> seeds_for_5pct;  // pairs a paired t-test needs for 5 % of mean_b
};

// The default baselines: C2 and C4 where the ablation has them, else its first controller.
std::vector<std::string> DefaultBaselines(const std::vector<std::string>& controllers);

// The baseline named "best" in --baselines: the controller whose force RMSE, the mean of its
// cells' means with every scenario weighted alike, is lowest among those ranked in every
// scenario (batch/table.h); none when no controller is.
constexpr const char* kBestBaseline = "best";
std::optional<std::string> BestController(const Ablation& a);

// Every controller against every baseline (itself left out), per scenario and metric, in
// the ablation's order; holm_p over all of them.
std::vector<PairedDifference> PairedDifferences(const Ablation& a,
                                                const std::vector<std::string>& baselines);

std::string PairedMarkdown(const Ablation& a, const std::vector<PairedDifference>& rows);
std::string PairedCsv(const std::vector<PairedDifference>& rows);

}  // namespace mmbench
