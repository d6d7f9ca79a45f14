#include "batch/paired.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <tuple>

#include "batch/table.h"

namespace mmbench {
namespace {

const std::vector<std::string> kPairedMetrics = {"rmse", "mae"};

// the normal's two-sided 5 % and one-sided 20 % quantiles: a paired t-test's size and power
constexpr double kZ975 = 1.959964, kZ80 = 0.841621;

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
  std::vector<double> d;
  double sum_b = 0.0;
  for (const auto& [seed, run_a] : a) {
    const auto found = b.find(seed);
    if (found == b.end()) continue;
    const AblationRun& run_b = *found->second;
    const bool div_a = run_a->metrics.status.stopped(), div_b = run_b.metrics.status.stopped();
    p.diverged_a += div_a;
    p.diverged_b += div_b;
    const Metric va = ForceMetric(run_a->metrics, metric), vb = ForceMetric(run_b.metrics, metric);
    if (div_a || div_b) continue;
    if (!va || !vb) {
      ++p.missing;
      continue;
    }
    d.push_back(*va - *vb);
    sum_b += *vb;
    p.a_lower += *va < *vb;
    p.ties += *va == *vb;
  }
  p.pairs = static_cast<int>(d.size());
  if (p.pairs == 0) return p;
  const CellStats s = Stats(d);
  p.mean = s.mean;
  p.mean_b = sum_b / p.pairs;
  if (p.pairs - p.ties > 0) p.sign_p = SignTestP(p.a_lower, p.pairs - p.ties);
  if (p.pairs > 1) {
    p.ci95 = s.ci95;
    const double delta = 0.05 * std::abs(*p.mean_b);
    if (delta > 0.0) {
      // a t-test needs two pairs at least
      p.seeds_for_5pct =
          std::max(2, static_cast<int>(std::ceil(std::pow((kZ975 + kZ80) * s.std / delta, 2.0))));
    }
  }
  return p;
}

}  // namespace

double SignTestP(int k, int n) {
  // P(X <= min(k, n - k)) for X ~ Binomial(n, 1/2), doubled
  double tail = 0.0;
  for (int i = 0; i <= std::min(k, n - k); ++i) {
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                     n * std::log(2.0));
  }
  return std::min(1.0, 2.0 * tail);
}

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
  return rows;
}

std::string PairedMarkdown(const Ablation& a, const std::vector<PairedDifference>& rows) {
  std::ostringstream md;
  md << "Paired differences of the normal force's tracking error, A - B, seed by seed (N): on "
        "one seed every controller meets the same base motion and sensor noise. Mean over the "
        "seeds where neither run diverged, its 95 % interval (Student's t), the change relative "
        "to B's mean, the seeds on which A is lower, the two-sided sign test over the seeds that "
        "differ, and the seeds a paired t-test (5 % level, 80 % power, the normal "
        "approximation) would need to detect 5 % of B's mean. Negative: A tracks better.\n\n"
     << "| Scenario | Metric | A - B | Mean | 95 % interval | Relative | A lower | Sign test p "
        "| Seeds for 5 % | Diverged A / B |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const PairedDifference& p : rows) {
    md << "| " << p.scenario << " | " << (p.metric == "rmse" ? "RMSE" : "MAE") << " | " << p.a
       << " - " << p.b << " | ";
    if (!p.mean) {
      md << "n/a | | | | | | ";
    } else {
      md << Signed(*p.mean) << " | ";
      if (p.ci95)
        md << '[' << Signed(*p.mean - *p.ci95) << ", " << Signed(*p.mean + *p.ci95) << ']';
      md << " | ";
      if (*p.mean_b != 0.0) md << Fixed(100.0 * *p.mean / std::abs(*p.mean_b), 1) << " %";
      md << " | " << p.a_lower << " of " << p.pairs << " | "
         << (p.sign_p ? Significant(*p.sign_p) : "") << " | "
         << (p.seeds_for_5pct ? std::to_string(*p.seeds_for_5pct) : "") << " | ";
    }
    md << p.diverged_a << " / " << p.diverged_b;
    if (p.missing) md << " (" << p.missing << " n/a)";
    md << " |\n";
  }
  md << '\n' << a.provenance << '\n';
  return md.str();
}

std::string PairedCsv(const std::vector<PairedDifference>& rows) {
  std::ostringstream csv;
  csv << "scenario,metric,a,b,pairs,mean,ci95,mean_b,a_lower,ties,sign_p,seeds_for_5pct,"
         "diverged_a,diverged_b,missing\n";
  csv.precision(17);
  const auto optional = [&](const auto& x) {
    if (x) csv << *x;
    csv << ',';
  };
  for (const PairedDifference& p : rows) {
    csv << CsvField(p.scenario) << ',' << p.metric << ',' << CsvField(p.a) << ',' << CsvField(p.b)
        << ',' << p.pairs << ',';
    optional(p.mean);
    optional(p.ci95);
    optional(p.mean_b);
    csv << p.a_lower << ',' << p.ties << ',';
    optional(p.sign_p);
    optional(p.seeds_for_5pct);
    csv << p.diverged_a << ',' << p.diverged_b << ',' << p.missing << '\n';
  }
  return csv.str();
}

}  // namespace mmbench
