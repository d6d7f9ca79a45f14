#include "batch/claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "batch/table.h"

namespace mmbench {
namespace {

const char* kLow = "low_dynamic";
const char* kHigh = "high_dynamic";
const std::vector<std::string> kUde = {"C1", "C2", "C3"};

std::string Num(double x) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3f", x);
  return b;
}

// the mean of a metric, or a reason why there is none
struct Mean {
  bool ok = false;
  double value = 0.0;
  std::string missing;
};
Mean Get(const Ablation& a, const std::string& s, const std::string& c, const std::string& metric) {
  const CellStats cell = Cell(a, s, c, metric);
  if (cell.ok == 0 && cell.diverged == 0) return {false, 0.0, "no runs of " + c + " on " + s};
  if (cell.diverged > 0) {
    return {false, 0.0,
            std::to_string(cell.diverged) + " run(s) of " + c + " on " + s + " diverged"};
  }
  return {true, cell.mean, ""};
}

}  // namespace

std::vector<Claim> CheckClaims(const Ablation& a) {
  std::vector<Claim> claims;

  // (a) and (b): each UDE controller against C4, in both scenarios
  Claim ca{"(a)", "C1, C2 and C3 improve RMSE and MAE over C4 in both scenarios", true, ""};
  Claim cb{"(b)", "C1, C2 and C3 cut |SSE| by more than 80 % against C4 in both scenarios", true,
           ""};
  for (const char* s : {kLow, kHigh}) {
    for (const std::string& c : kUde) {
      for (const char* metric : {"rmse", "mae", "sse_abs"}) {
        const Mean v = Get(a, s, c, metric), base = Get(a, s, "C4", metric);
        Claim& claim = std::string(metric) == "sse_abs" ? cb : ca;
        if (!v.ok || !base.ok) {
          claim.pass = false;
          claim.evidence += (v.ok ? base.missing : v.missing) + "; ";
          continue;
        }
        const double gain = Improvement(v.value, base.value);
        const bool pass = std::string(metric) == "sse_abs" ? gain > 80.0 : v.value < base.value;
        claim.pass = claim.pass && pass;
        claim.evidence += std::string(s) + " " + c + " " + metric + " " + Num(v.value) + " vs " +
                          Num(base.value) + " (" + Num(gain) + "%)" + (pass ? "" : " FAILS") + "; ";
      }
    }
  }
  claims.push_back(ca);
  claims.push_back(cb);

  // (c) the high-dynamic ranking
  Claim cc{"(c)", "high-dynamic: C1 has the lowest RMSE, MAE and |SSE|; RMSE C1 < C2 < C3 < C4",
           true, ""};
  for (const char* metric : {"rmse", "mae", "sse_abs"}) {
    std::vector<std::pair<double, std::string>> ranking;
    for (const char* c : {"C1", "C2", "C3", "C4"}) {
      const Mean v = Get(a, kHigh, c, metric);
      if (!v.ok) {
        cc.pass = false;
        cc.evidence += v.missing + "; ";
        continue;
      }
      ranking.emplace_back(v.value, c);
    }
    if (ranking.size() < 4) continue;
    const bool c1_lowest = std::min_element(ranking.begin(), ranking.end())->second == "C1";
    const bool ordered = std::is_sorted(ranking.begin(), ranking.end());
    const bool pass = c1_lowest && (std::string(metric) != "rmse" || ordered);
    cc.pass = cc.pass && pass;
    cc.evidence += std::string(metric) + ":";
    for (const auto& [value, id] : ranking) cc.evidence += " " + id + " " + Num(value);
    cc.evidence += pass ? "; " : " FAILS; ";
  }
  claims.push_back(cc);

  // (d) relative RMSE degradation from low- to high-dynamic
  Claim cd{"(d)", "from low- to high-dynamic, C1's RMSE degrades least", true, ""};
  std::vector<std::pair<double, std::string>> degradation;
  for (const char* c : {"C1", "C2", "C3", "C4"}) {
    const Mean low = Get(a, kLow, c, "rmse"), high = Get(a, kHigh, c, "rmse");
    if (!low.ok || !high.ok) {
      cd.pass = false;
      cd.evidence += (low.ok ? high.missing : low.missing) + "; ";
      continue;
    }
    degradation.emplace_back(100.0 * (high.value - low.value) / low.value, c);
    cd.evidence += std::string(c) + " " + Num(low.value) + " -> " + Num(high.value) + " (" +
                   Num(degradation.back().first) + "%); ";
  }
  if (degradation.size() == 4) {
    cd.pass = std::min_element(degradation.begin(), degradation.end())->second == "C1";
  }
  claims.push_back(cd);

  for (Claim& c : claims) {
    if (c.evidence.size() >= 2) c.evidence.resize(c.evidence.size() - 2);
  }
  return claims;
}

}  // namespace mmbench
