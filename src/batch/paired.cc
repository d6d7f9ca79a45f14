#include "batch/paired.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <tuple>

#include "batch/table.h"
#include "stats/distributions.h"

namespace mmbench {
namespace {

const std::vector<std::string> kPairedMetrics = {"rmse", "mae"};

std::string Signed(double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%+.3f", x);
  return buffer;
}

std::string Significant(double p) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", p);
  return buffer;
}

PairedDifference Pair(const std::map<std::uint64_t, const AblationRun*>& a,
                      const std::map<std::uint64_t, const AblationRun*>& b,
                      const std::string& metric) {
  PairedDifference p;
  std::vector<double> finished, outcomes;  // A - B where both finished; every seed's outcome
  double sum_b = 0.0;
  for (const auto& [seed, run_a] : a) {
    const auto found = b.find(seed);
    if (found == b.end()) continue;
    const AblationRun& run_b = *found->second;
    ++p.seeds;
    p.diverged_a += run_a->metrics.status.stopped();
    p.diverged_b += run_b.metrics.status.stopped();
    const Metric va = FinishedMetric(run_a->metrics, metric);
    const Metric vb = FinishedMetric(run_b.metrics, metric);
    p.finished_a += va.has_value();
    p.finished_b += vb.has_value();
    // a failure is worse than any finished run: an infinite difference, ranked last
    const double d = va && vb ? *va - *vb : va ? -INFINITY : vb ? INFINITY : 0.0;
    outcomes.push_back(d);
    p.a_better += d < 0.0;
    p.b_better += d > 0.0;
    p.ties += d == 0.0;
    if (va && vb) {
      finished.push_back(d);
      sum_b += *vb;
    }
  }
  if (p.seeds == 0) return p;
  p.ranked = 2 * p.finished_a >= p.seeds && 2 * p.finished_b >= p.seeds;
  if (p.a_better + p.b_better > 0) {
    p.sign_p = SignTestP(p.a_better, p.a_better + p.b_better);
    p.wilcoxon_p = WilcoxonSignedRankP(outcomes);
  }
  p.pairs = static_cast<int>(finished.size());
  if (p.pairs == 0) return p;
  const CellStats s = Stats(finished);
  p.mean = s.mean;
  p.mean_b = sum_b / p.pairs;
  if (p.pairs > 1) {
    p.ci95 = s.ci95;
    if (s.std > 0.0) p.seeds_for_5pct = PairsForPower(0.05 * std::abs(*p.mean_b) / s.std);
  }
  return p;
}

}  // namespace

std::vector<std::string> DefaultBaselines(const std::vector<std::string>& controllers) {
  std::vector<std::string> out;
  for (const char* id : {"C2", "C4"}) {
    if (std::find(controllers.begin(), controllers.end(), id) != controllers.end()) {
      out.push_back(id);
    }
  }
  if (out.empty() && !controllers.empty()) out.push_back(controllers.front());
  return out;
}

std::optional<std::string> BestController(const Ablation& a) {
  std::optional<std::string> best;
  double lowest = 0.0;
  for (const std::string& id : a.controllers) {
    double sum = 0.0;
    bool ranked = !a.scenarios.empty();
    for (const std::string& s : a.scenarios) {
      const CellStats c = Cell(a, s, id, "rmse");
      ranked = ranked && c.ranked();
      sum += c.mean;
    }
    const double mean = sum / static_cast<double>(std::max<size_t>(1, a.scenarios.size()));
    if (ranked && (!best || mean < lowest)) {
      best = id;
      lowest = mean;
    }
  }
  return best;
}

std::vector<PairedDifference> PairedDifferences(const Ablation& a,
                                                const std::vector<std::string>& baselines) {
  // each cell's runs by seed
  std::map<std::pair<std::string, std::string>, std::map<std::uint64_t, const AblationRun*>> runs;
  for (const AblationRun& r : a.runs) runs[{r.scenario, r.controller}][r.seed] = &r;
  std::vector<PairedDifference> rows;
  for (const std::string& scenario : a.scenarios) {
    for (const std::string& metric : kPairedMetrics) {
      for (const std::string& b : baselines) {
        for (const std::string& id : a.controllers) {
          if (id == b) continue;
          PairedDifference p = Pair(runs[{scenario, id}], runs[{scenario, b}], metric);
          p.scenario = scenario;
          p.metric = metric;
          p.a = id;
          p.b = b;
          rows.push_back(p);
        }
      }
    }
  }
  std::vector<double> p_values;
  for (const PairedDifference& p : rows) {
    if (p.wilcoxon_p) p_values.push_back(*p.wilcoxon_p);
  }
  const std::vector<double> adjusted = HolmAdjusted(p_values);
  size_t next = 0;
  for (PairedDifference& p : rows) {
    if (p.wilcoxon_p) p.holm_p = adjusted[next++];
  }
  return rows;
}

std::string PairedMarkdown(const Ablation& a, const std::vector<PairedDifference>& rows) {
  std::ostringstream md;
  md << "Paired comparisons of the normal force's tracking error, A against B, seed by seed: on "
        "one seed every controller meets the same base motion and sensor noise. Every seed both "
        "ran counts: A is better on a seed when its error is lower, or when it finished and B "
        "diverged, failed or has no value. The sign test over the seeds where one is better, "
        "the Wilcoxon signed-rank test over every seed (a failure ranked worse than any "
        "finished run), and the latter Holm-adjusted over the "
     << rows.size()
     << " rows of this table. Over the seeds both finished (n): the mean of A - B (N), its 95 % "
        "interval (Student's t), the change relative to B's mean, and the seeds a paired "
        "t-test (5 % level, 80 % power, noncentral t) needs to detect 5 % of B's mean. "
        "Negative: A tracks better. A row in which either finished fewer than half of the seeds "
        "is not ranked.\n\n"
     << "| Scenario | Metric | A - B | Finished A / B | A better / B better / neither | Sign "
        "test p | Wilcoxon p | Holm p | Mean (n) | 95 % interval | Relative | Seeds for 5 % "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto p_text = [](const std::optional<double>& p) { return p ? Significant(*p) : ""; };
  for (const PairedDifference& p : rows) {
    md << "| " << p.scenario << " | " << (p.metric == "rmse" ? "RMSE" : "MAE") << " | " << p.a
       << " - " << p.b << " | " << p.finished_a << " / " << p.finished_b << " of " << p.seeds
       << " | " << p.a_better << " / " << p.b_better << " / " << p.ties << " | ";
    if (p.ranked) {
      md << p_text(p.sign_p) << " | " << p_text(p.wilcoxon_p) << " | " << p_text(p.holm_p);
    } else {
      md << "not ranked | |";
    }
    md << " | ";
    if (!p.mean) {
      md << "n/a (n=0) | | | |\n";
      continue;
    }
    md << Signed(*p.mean) << " (n=" << p.pairs << ") | ";
    if (p.ci95) md << '[' << Signed(*p.mean - *p.ci95) << ", " << Signed(*p.mean + *p.ci95) << ']';
    md << " | ";
    if (*p.mean_b != 0.0) md << Fixed(100.0 * *p.mean / std::abs(*p.mean_b), 1) << " %";
    md << " | " << (p.seeds_for_5pct ? std::to_string(*p.seeds_for_5pct) : "") << " |\n";
  }
  md << '\n' << a.provenance << '\n';
  return md.str();
}

std::string PairedCsv(const std::vector<PairedDifference>& rows) {
  std::ostringstream csv;
  csv << "scenario,metric,a,b,seeds,finished_a,finished_b,diverged_a,diverged_b,a_better,"
         "b_better,ties,sign_p,wilcoxon_p,holm_p,ranked,pairs,mean,ci95,mean_b,seeds_for_5pct\n";
  csv.precision(17);
  const auto optional = [&](const auto& x, char end) {
    if (x) csv << *x;
    csv << end;
  };
  for (const PairedDifference& p : rows) {
    csv << CsvField(p.scenario) << ',' << p.metric << ',' << CsvField(p.a) << ',' << CsvField(p.b)
        << ',' << p.seeds << ',' << p.finished_a << ',' << p.finished_b << ',' << p.diverged_a
        << ',' << p.diverged_b << ',' << p.a_better << ',' << p.b_better << ',' << p.ties << ',';
    optional(p.sign_p, ',');
    optional(p.wilcoxon_p, ',');
    optional(p.holm_p, ',');
    csv << (p.ranked ? "true" : "false") << ',' << p.pairs << ',';
    optional(p.mean, ',');
    optional(p.ci95, ',');
    optional(p.mean_b, ',');
    optional(p.seeds_for_5pct, '\n');
  }
  return csv.str();
}

}  // namespace mmbench
