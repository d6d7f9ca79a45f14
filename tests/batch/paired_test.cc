// src/batch/paired.h on a hand-made ablation: C1 against C2 over seeds 1-3 with d = -0.2, -0.1,
// -0.3 N, a diverged C1 run at seed 4 and a C1 run without the metric at seed 5, both losses of
// C1: C1 better on 3 seeds, C2 on 2, sign test p = 2 P(X <= 2) = 1 for X binomial (5, 1/2); over
// the 3 seeds both finished, mean -0.2, 95 % interval -0.2 +- t(0.975, 2) x 0.1 / sqrt(3), and
// 24 seeds for a 5 % difference (noncentral t at an effect of 0.05 x 1.2 / 0.1 = 0.6, SciPy: 24;
// the normal approximation said 22); the ablation's baselines checked and its files written.
#include "batch/paired.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "batch/table.h"
#include "config/problems.h"
#include "stats/distributions.h"
#include "support/cli.h"

namespace mmbench {
namespace {

Ablation HandMade() {
  Ablation a;
  a.scenarios = {"s"};
  a.controllers = {"C2", "C1"};
  const auto add = [&a](const char* c, int seed, std::optional<double> rmse, bool ok = true) {
    AblationRun r{"s", c, static_cast<std::uint64_t>(seed), {}, 0.0};
    r.metrics.force_rmse = rmse;
    r.metrics.force_mae = rmse;
    if (!ok) r.metrics.status = {"diverged", 12.0, "non-finite position"};
    a.runs.push_back(r);
  };
  const double c1[] = {1.0, 1.1, 0.9};
  for (int seed = 1; seed <= 3; ++seed) {
    add("C1", seed, c1[seed - 1]);
    add("C2", seed, 1.2);
  }
  add("C1", 4, std::nullopt, false);
  add("C2", 4, 1.2);
  add("C1", 5, std::nullopt);  // a null metric, neither diverged
  add("C2", 5, 1.2);
  a.provenance = "mmbench test provenance";
  return a;
}

TEST(PairedTest, TheDifferencesAreThoseComputedByHand) {
  const std::vector<PairedDifference> rows = PairedDifferences(HandMade(), {"C2"});
  ASSERT_EQ(rows.size(), 2u);  // RMSE and MAE of C1 - C2
  const PairedDifference& p = rows[0];
  EXPECT_EQ(p.metric, "rmse");
  EXPECT_EQ(p.a, "C1");
  EXPECT_EQ(p.b, "C2");
  EXPECT_EQ(p.seeds, 5);
  EXPECT_EQ(p.finished_a, 3);
  EXPECT_EQ(p.finished_b, 5);
  EXPECT_EQ(p.diverged_a, 1);
  EXPECT_EQ(p.diverged_b, 0);
  EXPECT_EQ(p.a_better, 3);
  EXPECT_EQ(p.b_better, 2);
  EXPECT_EQ(p.ties, 0);
  EXPECT_TRUE(p.ranked);
  EXPECT_NEAR(*p.sign_p, 1.0, 1e-12);
  EXPECT_EQ(*p.wilcoxon_p, WilcoxonSignedRankP({-0.2, -0.1, -0.3, INFINITY, INFINITY}));
  EXPECT_EQ(*p.holm_p, std::min(1.0, 2.0 * *p.wilcoxon_p));  // two rows with the same p
  EXPECT_EQ(p.pairs, 3);
  EXPECT_NEAR(*p.mean, -0.2, 1e-12);
  EXPECT_NEAR(*p.ci95, 4.302652729911275 * 0.1 / std::sqrt(3.0), 1e-11);
  EXPECT_NEAR(*p.mean_b, 1.2, 1e-12);
  EXPECT_EQ(*p.seeds_for_5pct, 24);
  const std::string md = PairedMarkdown(HandMade(), rows);
  EXPECT_NE(md.find("| s | RMSE | C1 - C2 | 3 / 5 of 5 | 3 / 2 / 0 | 1 | "), std::string::npos)
      << md;
  EXPECT_NE(md.find(" | -0.200 (n=3) | [-0.448, +0.048] | -16.7 % | 24 |"), std::string::npos)
      << md;
  EXPECT_NE(PairedCsv(rows).find("s,rmse,C1,C2,5,3,5,1,0,3,2,0,1,"), std::string::npos)
      << PairedCsv(rows);
}

// A controller that finishes fewer than half of the seeds is not ranked, however well its
// survivors did: its row gives the counts and the mean over both finished, never a verdict.
TEST(PairedTest, ACellOfSurvivorsIsNotRanked) {
  Ablation a = HandMade();
  for (AblationRun& r : a.runs) {
    if (r.controller == "C1" && r.seed >= 2) r.metrics.status = {"diverged", 3.0, "NaN"};
  }
  const PairedDifference p = PairedDifferences(a, {"C2"})[0];
  EXPECT_EQ(p.finished_a, 1);
  EXPECT_FALSE(p.ranked);
  EXPECT_EQ(p.a_better, 1);
  EXPECT_EQ(p.b_better, 4);
  const std::string md = PairedMarkdown(a, {p});
  EXPECT_NE(md.find("| 1 / 5 of 5 | 1 / 4 / 0 | not ranked | | | -0.200 (n=1) |"),
            std::string::npos)
      << md;
  EXPECT_NE(PairedCsv({p}).find(",false,1,"), std::string::npos) << PairedCsv({p});
  EXPECT_NE(TableMarkdown(a).find("| not ranked (1 of 5 finished) [4 diverged]"), std::string::npos)
      << TableMarkdown(a);
  EXPECT_NE(TableMarkdown(a).find("| C1 | 1 of 5; 20 % [4, 62] |"), std::string::npos)
      << TableMarkdown(a);
}

// Seeds of every kind, A = C1 against B = C2, the RMSE's values dyadic so that a tie is exact:
//   1: 1.0 vs 1.25 (A lower)   2: 1.5 vs 1.5 (a tie)   3: 1.5 vs 1.25   4: 2.0 vs 1.5
//   5: A diverged (its RMSE still there), B 1.0   6: A 1.0, B diverged   7: both diverged
//   8: A's RMSE null, B 1.0   9: A 1.0, B's null   10: A only   11: B only
//   12: A failed (its controller stopped it), B 1.0   13: A degraded 1.25 vs 1.0   14: 1.0 vs 0.5
// The MAE is the RMSE with A and B swapped.
Ablation EveryKindOfSeed() {
  Ablation a;
  a.scenarios = {"s"};
  a.controllers = {"C2", "C1"};
  const auto add = [&a](const char* c, int seed, std::optional<double> rmse,
                        std::optional<double> mae, const char* state = "ok") {
    AblationRun r{"s", c, static_cast<std::uint64_t>(seed), {}, 0.0};
    r.metrics.force_rmse = rmse;
    r.metrics.force_mae = mae;
    r.metrics.status.state = state;
    a.runs.push_back(r);
  };
  const auto both = [&add](int seed, std::optional<double> va, std::optional<double> vb,
                           const char* state_a = "ok", const char* state_b = "ok") {
    add("C1", seed, va, vb, state_a);
    add("C2", seed, vb, va, state_b);
  };
  both(1, 1.0, 1.25);
  both(2, 1.5, 1.5);
  both(3, 1.5, 1.25);
  both(4, 2.0, 1.5);
  both(5, 0.5, 1.0, "diverged");
  both(6, 1.0, 0.5, "ok", "diverged");
  both(7, 1.0, 1.0, "diverged", "diverged");
  both(8, std::nullopt, 1.0);
  both(9, 1.0, std::nullopt);
  add("C1", 10, 1.0, 1.0);
  add("C2", 11, 1.0, 1.0);
  both(12, 0.5, 1.0, "failed");
  both(13, 1.25, 1.0, "degraded");
  both(14, 1.0, 0.5);
  a.provenance = "mmbench test provenance";
  return a;
}

TEST(PairedTest, TiesMissingAndDivergedSeedsCountedByHand) {
  const Ablation a = EveryKindOfSeed();
  const std::vector<PairedDifference> rows = PairedDifferences(a, {"C2"});
  ASSERT_EQ(rows.size(), 2u);
  // both ran seeds 1-9 and 12-14; paired: seeds 1, 2, 3, 4, 13, 14; d = -0.25, 0, 0.25, 0.5,
  // 0.25, 0.5 (RMSE); the losses: of A at 5, 8, 12 (RMSE) or 5, 9, 12 (MAE), of B at 6, 9 or 6, 8
  const std::vector<double> outcomes_rmse = {
      -0.25, 0.0, 0.25, 0.5, INFINITY, -INFINITY, 0.0, INFINITY, -INFINITY, INFINITY, 0.25, 0.5};
  for (const PairedDifference& p : rows) {
    SCOPED_TRACE(p.metric);
    const bool rmse = p.metric == "rmse";
    const double sign = rmse ? 1.0 : -1.0;
    EXPECT_EQ(p.seeds, 12);
    EXPECT_EQ(p.finished_a, 8);
    EXPECT_EQ(p.finished_b, 9);
    EXPECT_EQ(p.diverged_a, 3);           // seeds 5, 7, 12
    EXPECT_EQ(p.diverged_b, 2);           // seeds 6, 7
    EXPECT_EQ(p.ties, 2);                 // seeds 2 and 7
    EXPECT_EQ(p.a_better, rmse ? 3 : 6);  // 1, 6, 9; or 3, 4, 6, 8, 13, 14
    EXPECT_EQ(p.b_better, rmse ? 7 : 4);  // 3, 4, 5, 8, 12, 13, 14; or 1, 5, 9, 12
    EXPECT_TRUE(p.ranked);
    // the sign test over the 10 seeds with a better one: 2 P(X <= 3) or 2 P(X <= 4)
    EXPECT_NEAR(*p.sign_p, (rmse ? 2.0 * 176 : 2.0 * 386) / 1024.0, 1e-15);
    if (rmse) EXPECT_EQ(*p.wilcoxon_p, WilcoxonSignedRankP(outcomes_rmse));
    EXPECT_EQ(p.pairs, 6);
    EXPECT_NEAR(*p.mean, sign * 1.25 / 6.0, 1e-15);
    // B's mean: 1.25 + 1.5 + 1.25 + 1.5 + 1.0 + 0.5, or A's values for the MAE
    EXPECT_NEAR(*p.mean_b, (p.metric == "rmse" ? 7.0 : 8.25) / 6.0, 1e-15);
  }
  const std::string md = PairedMarkdown(a, rows);
  EXPECT_NE(md.find("| s | RMSE | C1 - C2 | 8 / 9 of 12 | 3 / 7 / 2 | 0.344 | "), std::string::npos)
      << md;
  EXPECT_NE(md.find(" | +0.208 (n=6) | "), std::string::npos) << md;
  EXPECT_NE(md.find("| s | MAE | C1 - C2 | 8 / 9 of 12 | 6 / 4 / 2 | 0.754 | "), std::string::npos)
      << md;
  // the CSV's counts: seeds, finished, diverged, better, ties
  const std::string csv = PairedCsv(rows);
  EXPECT_NE(csv.find("s,rmse,C1,C2,12,8,9,3,2,3,7,2,0.34375,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",true,6,"), std::string::npos) << csv;

  // each cell's own counts, over all its runs paired or not: C1 averages seeds 1-4, 6, 9, 10,
  // 13, 14 (13 degraded) and leaves out 5, 7, 12 (stopped) and 8 (null); C2 averages 1-5, 8,
  // 11-14 and leaves out 6, 7 (diverged) and 9 (null)
  const CellStats c1 = Cell(a, "s", "C1", "rmse"), c2 = Cell(a, "s", "C2", "rmse");
  EXPECT_EQ(c1.n, 9);
  EXPECT_EQ(c1.runs, 13);
  EXPECT_EQ(c1.diverged, 2);
  EXPECT_EQ(c1.failed, 1);
  EXPECT_EQ(c1.missing, 1);
  EXPECT_EQ(c1.degraded, 1);
  EXPECT_NEAR(c1.mean, (1.0 + 1.5 + 1.5 + 2.0 + 1.0 + 1.0 + 1.0 + 1.25 + 1.0) / 9.0, 1e-15);
  EXPECT_EQ(c2.n, 10);
  EXPECT_EQ(c2.diverged, 2);
  EXPECT_EQ(c2.missing, 1);
  EXPECT_EQ(c2.degraded, 0);
  EXPECT_NE(TableMarkdown(a).find("[2 diverged, 1 failed, 1 degraded, 1 n/a]"), std::string::npos)
      << TableMarkdown(a);
}

TEST(PairedTest, OnePairHasAMeanButNoIntervalAndNoPairNothing) {
  Ablation a = HandMade();
  a.runs.erase(a.runs.begin() + 2, a.runs.begin() + 6);  // seeds 2 and 3
  const PairedDifference one = PairedDifferences(a, {"C2"})[0];
  EXPECT_EQ(one.pairs, 1);
  EXPECT_NEAR(*one.mean, -0.2, 1e-12);
  EXPECT_FALSE(one.ci95);
  EXPECT_FALSE(one.seeds_for_5pct);
  a.runs.erase(a.runs.begin(), a.runs.begin() + 2);  // seed 1
  const PairedDifference none = PairedDifferences(a, {"C2"})[0];
  EXPECT_EQ(none.pairs, 0);
  EXPECT_FALSE(none.mean);
  EXPECT_EQ(*none.sign_p, 0.5);  // seeds 4 and 5 still count: C1 lost both
  EXPECT_NE(PairedMarkdown(a, {none}).find("| n/a (n=0) |"), std::string::npos)
      << PairedMarkdown(a, {none});
  // every row of the table has the header's columns, with and without values
  std::istringstream md(
      PairedMarkdown(HandMade(), {none, one, PairedDifferences(HandMade(), {"C2"})[0]}));
  std::string line;
  std::vector<long> bars;
  while (std::getline(md, line)) {
    if (line.rfind("| ", 0) == 0) bars.push_back(std::count(line.begin(), line.end(), '|'));
  }
  ASSERT_EQ(bars.size(), 4u);  // the header and three rows
  for (long b : bars) EXPECT_EQ(b, bars.front());
}

TEST(PairedTest, TheBaselinesAreC2AndC4WhereRunElseTheFirst) {
  EXPECT_EQ(DefaultBaselines({"C4", "C3", "C2", "C1"}), (std::vector<std::string>{"C2", "C4"}));
  EXPECT_EQ(DefaultBaselines({"C2", "C1_full"}), (std::vector<std::string>{"C2"}));
  EXPECT_EQ(DefaultBaselines({"C3", "C1"}), (std::vector<std::string>{"C3"}));
}

TEST(PairedTest, TheAblationWritesItsPairedDifferencesAndRefusesAnUnknownBaseline) {
  const testing::TempDir dir("paired_cli", false);
  const std::string common = "ablation " + std::string(MMBENCH_SOURCE_DIR) +
                             "/scenarios/paper/low_dynamic.yaml --seeds 2 --controllers C1,C2 "
                             "--timeseries none --set duration=1";
  const testing::Outcome bad =
      testing::RunMmbench(common + " --baselines C4 --out " + (dir.path() / "bad").string());
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--baselines"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "bad"));
  const testing::Outcome ok =
      testing::RunMmbench(common + " --out " + (dir.path() / "ok").string());
  ASSERT_EQ(ok.code, 0) << ok.output;
  const std::string md = testing::ReadFile(dir.path() / "ok" / "paired.md");
  EXPECT_NE(md.find("| low_dynamic | RMSE | C1 - C2 |"), std::string::npos) << md;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "ok" / "paired.csv"));
}

}  // namespace
}  // namespace mmbench

namespace mmbench {
namespace {

TEST(PairedTest, TheBestIsTheLowestMeanRankedInEveryScenario) {
  // over two scenarios: A the lowest (0.5, 0.5) but in "t" only 1 of its 3 runs finished; B
  // (1.0, 2.0) mean 1.5; C (1.8, 1.0) mean 1.4: C is the best, though B wins "s"
  Ablation a;
  a.scenarios = {"s", "t"};
  a.controllers = {"A", "B", "C"};
  const auto add = [&a](const char* s, const char* c, int seed, double rmse, bool ok = true) {
    AblationRun r{s, c, static_cast<std::uint64_t>(seed), {}, 0.0};
    r.metrics.force_rmse = rmse;
    if (!ok) r.metrics.status = {"diverged", 3.0, "non-finite position"};
    a.runs.push_back(r);
  };
  for (int seed = 1; seed <= 3; ++seed) {
    add("s", "A", seed, 0.5);
    add("t", "A", seed, 0.5, seed == 1);
    add("s", "B", seed, 1.0);
    add("t", "B", seed, 2.0);
    add("s", "C", seed, 1.8);
    add("t", "C", seed, 1.0);
  }
  EXPECT_EQ(BestController(a), "C");
  a.runs.erase(std::remove_if(a.runs.begin(), a.runs.end(),
                              [](const AblationRun& r) { return r.controller != "A"; }),
               a.runs.end());
  a.controllers = {"A"};
  EXPECT_EQ(BestController(a), std::nullopt);
}

}  // namespace
}  // namespace mmbench
