// Controller plug-ins through the command line: the example plug-in (a task-space PD with its
// own parameter section) runs beside the built-in controllers, its section is checked at file,
// line and key like a built-in one and written back, and plug-ins that would clash are refused.
#include "controllers/plugin.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/cli.h"

namespace mmbench {
namespace {

using testing::ReadFile;
using testing::RunMmbench;
using testing::TempDir;
using testing::WriteFile;

const std::string kPlugin = std::string(" --plugin ") + TASK_PD_PLUGIN;
const std::string kScenario =
    std::string(MMBENCH_SOURCE_DIR) + "/scenarios/paper/high_dynamic.yaml";

TEST(PluginTest, RunsWithItsParametersAndNamesItselfInTheProvenance) {
  TempDir dir("plugin_run");
  const auto run = [&](const std::string& name, const std::string& kp) {
    return RunMmbench("run " + kScenario + kPlugin + " --controller task_pd --set duration=1" +
                      " --set task_pd.kp=" + kp + " --out " + (dir.path() / name).string());
  };
  const testing::Outcome soft = run("soft", "300"), stiff = run("stiff", "900");
  ASSERT_EQ(soft.code, 0) << soft.output;
  ASSERT_EQ(stiff.code, 0) << stiff.output;
  EXPECT_NE(ReadFile(dir.path() / "soft/timeseries.csv"),
            ReadFile(dir.path() / "stiff/timeseries.csv"));

  const std::string resolved = ReadFile(dir.path() / "stiff/scenario.resolved.yaml");
  EXPECT_NE(resolved.find("task_pd:"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("kp: 900"), std::string::npos) << resolved;
  const nlohmann::json metrics = nlohmann::json::parse(ReadFile(dir.path() / "stiff/metrics.json"));
  const nlohmann::json& plugins = metrics.at("provenance").at("plugins");
  ASSERT_EQ(plugins.size(), 1u) << metrics.dump(2);
  EXPECT_EQ(plugins[0].at("file"), "libtask_pd_plugin.so");
  EXPECT_EQ(plugins[0].at("hash").get<std::string>().rfind("content ", 0), 0u);

  // the resolved scenario loads back as it is, its section with it
  const testing::Outcome again =
      RunMmbench("run " + (dir.path() / "stiff/scenario.resolved.yaml").string() + kPlugin +
                 " --out " + (dir.path() / "again").string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(ReadFile(dir.path() / "again/timeseries.csv"),
            ReadFile(dir.path() / "stiff/timeseries.csv"));
}

TEST(PluginTest, StandsInTheAblationTableBesideTheBuiltIns) {
  TempDir dir("plugin_ablation");
  const testing::Outcome out =
      RunMmbench("ablation" + kPlugin + " --controllers C4,task_pd --seeds 1 --set duration=1" +
                 " --out " + (dir.path() / "a").string());
  ASSERT_EQ(out.code, 0) << out.output;
  const std::string table = ReadFile(dir.path() / "a/table.md");
  EXPECT_NE(table.find("| task_pd |"), std::string::npos) << table;
  EXPECT_NE(table.find("| C4 |"), std::string::npos) << table;
}

struct BadSection {
  const char* yaml;      // the scenario's task_pd section
  const char* expected;  // "line: key: message"
};

TEST(PluginTest, ItsSectionIsCheckedAtFileLineAndKey) {
  TempDir dir("plugin_section");
  for (const BadSection& bad : {
           BadSection{"task_pd:\n  kp: abc\n", ":3:7: task_pd.kp: must be a number"},
           BadSection{"task_pd:\n  kpp: 1\n",
                      ":3:3: task_pd.kpp: unknown key; did you mean 'task_pd.kp'?"},
           BadSection{"task_pd:\n  kd: -1\n", ":3:7: task_pd.kd:"},
           BadSection{"task_pd:\n  force_feedforward: 3\n", ":3:22: task_pd.force_feedforward:"},
           BadSection{"task_pd:\n  kp: 10\n  kd: 0\n",
                      ":4:7: task_pd.kd: must be above 0 when kp is"},
           BadSection{"task_pd: 3\n", ":2:10: task_pd: must be a map of keys"},
       }) {
    const std::filesystem::path file = dir.path() / "s.yaml";
    WriteFile(file, "control: {controller: task_pd}\n" + std::string(bad.yaml));
    const testing::Outcome out =
        RunMmbench("run " + file.string() + kPlugin + " --out " + (dir.path() / "o").string());
    EXPECT_EQ(out.code, 2) << bad.yaml << out.output;
    EXPECT_NE(out.output.find(file.string() + bad.expected), std::string::npos)
        << bad.yaml << out.output;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "o"));
  }
}

TEST(PluginTest, WithoutItTheSectionAndTheControllerAreUnknownWithAHint) {
  TempDir dir("plugin_missing");
  for (const char* option : {" --set task_pd.kp=300", " --controller task_pd"}) {
    const testing::Outcome out =
        RunMmbench("run " + kScenario + option + " --out " + (dir.path() / "o").string());
    EXPECT_EQ(out.code, 2) << out.output;
    EXPECT_NE(out.output.find("--plugin FILE"), std::string::npos) << out.output;
  }
}

TEST(PluginTest, OneThatWouldClashIsRefusedBeforeAnythingRuns) {
  TempDir dir("plugin_refused");
  for (const auto& [kind, reason] : std::vector<std::pair<std::string, std::string>>{
           {"other_abi", "built for plug-in interface " + std::to_string(kPluginAbi + 1)},
           {"scenario_key", "its section 'task' is a key of the scenario itself"},
           {"built_in_id", "its controller id 'C1' is registered already"},
           {"unsafe_id", "its controller id '../escape' is no safe name"},
           {"no_controller", "it registers no controller"},
           {"bad_tuning",
            "its controller 'tuned' tunes 'tuned.kp': a log-scaled dimension needs "
            "bounds > 0"},
           {"throws", "its registration failed: parameter section 'thrower' added twice"},
       }) {
    const std::string lib = std::string(REFUSED_PLUGIN_DIR) + "/librefused_" + kind + ".so";
    const testing::Outcome out = RunMmbench("run " + kScenario + " --plugin " + lib + " --out " +
                                            (dir.path() / "o").string());
    EXPECT_EQ(out.code, 2) << kind << out.output;
    EXPECT_NE(out.output.find("command line (--plugin " + lib +
                              "): --plugin: plug-in refused: " + reason),
              std::string::npos)
        << kind << out.output;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "o"));
  }
  for (const std::string& lib : std::vector<std::string>{
           "/nonexistent/libx.so", std::string(MMBENCH_SOURCE_DIR) + "/README.md"}) {
    const testing::Outcome out = RunMmbench("validate " + kScenario + " --plugin " + lib);
    EXPECT_EQ(out.code, 2) << out.output;
    EXPECT_NE(out.output.find("plug-in refused"), std::string::npos) << out.output;
  }
}

// a run of the misbehaving plug-in `kind` (tests/controllers/plugins/misbehaving_plugin.cc)
testing::Outcome RunMisbehaving(const std::string& kind, const std::filesystem::path& out) {
  const std::string lib = std::string(REFUSED_PLUGIN_DIR) + "/libmisbehaving_" + kind + ".so";
  return RunMmbench("run " + kScenario + " --plugin " + lib +
                    " --controller wrong --set duration=0.1 --out " + out.string());
}

TEST(PluginTest, TorquesNotFiniteOrResizedFailTheRunWithTheReason) {
  TempDir dir("plugin_torques");
  for (const auto& [kind, reason] : std::vector<std::pair<std::string, std::string>>{
           {"nan_torque", "returned a non-finite torque: tau[1] = nan"},
           {"inf_torque", "returned a non-finite torque: tau[0] = inf"},
           {"resized_tau", "resized tau to 3 entries (the arm has 6 joints)"},
       }) {
    const testing::Outcome out = RunMisbehaving(kind, dir.path() / kind);
    EXPECT_EQ(out.code, 3) << kind << out.output;  // kExitDiverged: stopped, outputs written
    const nlohmann::json metrics =
        nlohmann::json::parse(ReadFile(dir.path() / kind / "metrics.json"));
    EXPECT_EQ(metrics.at("status").at("state"), "failed") << kind << metrics.dump(1);
    EXPECT_NE(metrics.at("status").at("reason").get<std::string>().find(reason), std::string::npos)
        << kind << metrics.dump(1);
    EXPECT_DOUBLE_EQ(metrics.at("status").at("time").get<double>(), 0.0) << kind;
  }
}

TEST(PluginTest, AFactoryMakingNothingOrThrowingAnythingEndsWithTheReason) {
  TempDir dir("plugin_factory");
  for (const auto& [kind, reason] : std::vector<std::pair<std::string, std::string>>{
           {"null_factory", "controller 'wrong': its factory made none"},
           {"factory_throws_int", "its factory threw something not a std::exception"},
       }) {
    const testing::Outcome out = RunMisbehaving(kind, dir.path() / "o");
    EXPECT_EQ(out.code, 1) << kind << out.output;
    EXPECT_NE(out.output.find(reason), std::string::npos) << kind << out.output;
    EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << kind;  // no staging folder left
  }
  const testing::Outcome out = RunMisbehaving("registration_throws_int", dir.path() / "o");
  EXPECT_EQ(out.code, 2) << out.output;
  EXPECT_NE(out.output.find("plug-in refused: its registration failed: it threw something not a "
                            "std::exception"),
            std::string::npos)
      << out.output;
}

TEST(PluginTest, LoadedTwiceIsLoadedOnce) {
  TempDir dir("plugin_twice");
  const testing::Outcome out =
      RunMmbench("run " + kScenario + kPlugin + kPlugin + " --controller task_pd" +
                 " --set duration=0.01 --out " + (dir.path() / "o").string());
  EXPECT_EQ(out.code, 0) << out.output;
}

}  // namespace
}  // namespace mmbench
