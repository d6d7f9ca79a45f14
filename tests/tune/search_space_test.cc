// The tuner's pieces against hand-worked values: the objective's scores, the unit cube's map to
// the fields' values, the space declared by C1-C4 checked against a scenario, the tuned fragment
// loading back to the values searched, and the fragments' refusals.
#include "tune/search_space.h"

#include <gtest/gtest.h>

#include <cmath>

#include "config/fragment.h"
#include "config/problems.h"
#include "scenario/load.h"
#include "support/cli.h"
#include "tune/objective.h"

namespace mmbench {
namespace {

using testing::TempDir;
using testing::WriteFile;

const std::string kLow = std::string(MMBENCH_SOURCE_DIR) + "/scenarios/paper/low_dynamic.yaml";

RunMetrics Metrics(const std::string& state, std::optional<double> rmse) {
  RunMetrics m;
  m.status.state = state;
  m.force_rmse = rmse;
  return m;
}

TEST(TuneObjective, CountsEveryRunWithItsPenalty) {
  // ok 1 N; degraded 2 N + 10; diverged: 20 + 10; ok at 35 N: capped at 20; ok without an RMSE:
  // lost, 20 + 10
  const Score s = ScoreRuns({Metrics("ok", 1.0), Metrics("degraded", 2.0), Metrics("diverged", 0.5),
                             Metrics("ok", 35.0), Metrics("ok", std::nullopt)},
                            {10.0});
  EXPECT_DOUBLE_EQ(s.objective, (1.0 + 12.0 + 30.0 + 20.0 + 30.0) / 5.0);
  EXPECT_EQ(s.ok, 2);
  EXPECT_EQ(s.degraded, 1);
  EXPECT_EQ(s.lost, 2);
  EXPECT_DOUBLE_EQ(ScoreRuns({Metrics("failed", std::nullopt)}, {0.0}).objective, kForceRmseCap);
}

TEST(TuneSpace, MapsTheUnitCubeToRoundedValues) {
  Dimension log{{"task_control.K_d", {0}, 20.0, 2000.0, true, ""}, "k", 200.0};
  EXPECT_DOUBLE_EQ(log.Value(0.0), 20.0);
  EXPECT_DOUBLE_EQ(log.Value(1.0), 2000.0);
  EXPECT_DOUBLE_EQ(log.Value(0.5), 200.0);   // the geometric mean
  EXPECT_DOUBLE_EQ(log.Value(0.25), 63.25);  // 20 * 10^0.5 = 63.2456 to four digits
  EXPECT_DOUBLE_EQ(log.Value(-1.0), 20.0);
  EXPECT_NEAR(log.Unit(200.0), 0.5, 1e-12);
  Dimension linear{{"x.y", {}, -1.0, 3.0, false, ""}, "x.y", 0.0};
  EXPECT_DOUBLE_EQ(linear.Value(0.5), 1.0);
  EXPECT_DOUBLE_EQ(linear.Value(1.0 / 3.0), 0.3333);
  EXPECT_NEAR(linear.Unit(0.0), 0.25, 1e-12);
}

TEST(TuneSpace, IsTheControllersDeclarationAtTheScenariosValues) {
  const Scenario s = LoadScenario(kLow, {"control.controller=C1"});
  const SearchSpace c1 = MakeSearchSpace("C1", kLow, s, {"control.controller=C1"}, {});
  ASSERT_EQ(c1.dimensions.size(), 7u);
  EXPECT_EQ(c1.dimensions[0].name, "task_control.K_d[0,1,2]");
  EXPECT_EQ(c1.dimensions[4].name, "task.K_f[1]");
  EXPECT_EQ(c1.dimensions[6].name, "task_control.G_f1_bandwidth_scale");
  // the paper's gains: K_d 200 N/m, 20 N m/rad, D_d 2, 1, K_f 5, the filters unscaled
  const std::vector<double> published{200.0, 2.0, 20.0, 1.0, 5.0, 1.0, 1.0};
  for (size_t i = 0; i < published.size(); ++i) {
    EXPECT_DOUBLE_EQ(c1.dimensions[i].published, published[i]) << c1.dimensions[i].name;
    EXPECT_DOUBLE_EQ(c1.dimensions[i].Value(c1.Published()[i]), published[i]);
  }
  EXPECT_EQ(MakeSearchSpace("C4", kLow, s, {}, {}).dimensions.size(), 5u);
  EXPECT_EQ(MakeSearchSpace("C3", kLow, s, {}, {}).dimensions.size(), 6u);

  const SearchSpace narrowed = MakeSearchSpace("C4", kLow, s, {}, {"task.K_f[1]=1:8"});
  EXPECT_DOUBLE_EQ(narrowed.dimensions[4].tunable.lo, 1.0);
  EXPECT_DOUBLE_EQ(narrowed.dimensions[4].tunable.hi, 8.0);
  EXPECT_EQ(narrowed.Overrides(std::vector<double>(5, 1.0)).back(), "task.K_f[1]=8");
}

TEST(TuneSpace, RefusesARangeNamingIt) {
  const Scenario s = LoadScenario(kLow);
  for (const auto& [range, message] : std::vector<std::pair<std::string, std::string>>{
           {"task.K_f=1:5", "no dimension 'task.K_f'; the dimensions are task_control.K_d"},
           {"task.K_f[1]=5:1", "its bounds are not finite with lo < hi"},
           {"task.K_f[1]=0:5", "a log-scaled dimension needs bounds > 0"},
           {"task.K_f[1]=nan:5", "a range is NAME=LO:HI with finite numbers"},
           {"task.K_f[1]", "a range is NAME=LO:HI"},
           {"task_control.K_d[0,1,2]=10:2e6", "its bound 2e+06 does not load"},
       }) {
    try {
      MakeSearchSpace("C4", kLow, s, {}, {range});
      ADD_FAILURE() << range;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("--range"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(MakeSearchSpace("joint_pd", kLow, s, {}, {}), InputError);
}

TEST(TuneFragment, LoadsBackToTheValuesSearched) {
  TempDir dir("tune_fragment");
  const Scenario s = LoadScenario(kLow, {"control.controller=C2"});
  const SearchSpace space = MakeSearchSpace("C2", kLow, s, {}, {});
  const std::vector<double> u{0.1, 0.9, 0.3, 0.7, 0.5, 0.2};
  const std::string path = (dir.path() / "tuned.yaml").string();
  WriteFile(path, TunedFragment(space, u, s, "a header\nof two lines"));
  const Scenario tuned = LoadScenario(kLow, FragmentOverrides(path));
  EXPECT_EQ(tuned.control.controller, "C2");
  std::vector<std::string> sets;
  for (const std::string& set : space.Overrides(u)) sets.push_back(set);
  sets.push_back("control.controller=C2");
  // the same scenario as the overrides of the point make, to the bit
  EXPECT_EQ(ResolvedYaml(tuned), ResolvedYaml(LoadScenario(kLow, sets)));
  const std::string text = testing::ReadFile(path);
  EXPECT_EQ(text.rfind("# a header\n# of two lines\ncontrol:", 0), 0u) << text;
}

TEST(TuneFragment, RefusesWhatIsNoScenarioMap) {
  TempDir dir("tune_fragment_bad");
  std::string deep = "a:\n";
  for (int i = 1; i < 12; ++i) deep += std::string(2 * i, ' ') + "b:\n";
  deep += std::string(24, ' ') + "c: 1\n";
  for (const auto& [text, message] : std::vector<std::pair<std::string, std::string>>{
           {"- 1\n- 2\n", "f.yaml:1:1: the document must be a map of keys"},
           {"task:\n  K_f.x: 1\n", "f.yaml:2:3: task.K_f.x: is no key of a scenario"},
           {"task:\n  \"a[0]\": 1\n", "is no key of a scenario"},
           {deep, "maps nest deeper than a scenario's"},
       }) {
    const std::string path = (dir.path() / "f.yaml").string();
    WriteFile(path, text);
    try {
      FragmentOverrides(path);
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  const std::string path = (dir.path() / "ok.yaml").string();
  WriteFile(path, "task:\n  K_f: [0, 4, 0, 0, 0, 0]\ncontrol:\n  controller: C4\n");
  EXPECT_EQ(FragmentOverrides(path),
            (std::vector<std::string>{"task.K_f=[0, 4, 0, 0, 0, 0]", "control.controller=C4"}));
}

}  // namespace
}  // namespace mmbench
