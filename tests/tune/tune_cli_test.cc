// mmbench tune as a user runs it: the same seed gives the same search, file for file; a SIGKILL
// and the same command again give the uninterrupted result, the evaluations made before the kill
// not run again; the tuned fragment reproduces the objective it was chosen for; bad budgets and
// ranges exit 2 naming the option.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "support/cli.h"

namespace {

namespace fs = std::filesystem;
using mmbench::testing::Outcome;
using mmbench::testing::ReadFile;
using mmbench::testing::RunMmbench;
using mmbench::testing::SpawnMmbench;
using mmbench::testing::TempDir;

const std::string kLow = std::string(MMBENCH_SOURCE_DIR) + "/scenarios/paper/low_dynamic.yaml";
// a wipe of one force level, 5 s of contact: about a quarter of the paper's run
const std::vector<std::string> kShort = {"--set", "duration=27",
                                         "--set", "task.release_start=25",
                                         "--set", "task.release_end=26",
                                         "--set", "task.force_times=[20.0]",
                                         "--set", "task.force_levels=[5.0]"};

// C4's five dimensions at the fewest evaluations they allow (30), one training run each
std::vector<std::string> Tune(const fs::path& out, const std::string& seed) {
  std::vector<std::string> args = {
      "tune", "C4",     "--budget", "30",     "--scenario", kLow,    "--train-seeds",
      "1",    "--seed", seed,       "--jobs", "2",          "--out", out.string()};
  args.insert(args.end(), kShort.begin(), kShort.end());
  return args;
}

std::string Line(const std::vector<std::string>& args) {
  std::string line;
  for (const std::string& a : args) line += " '" + a + "'";
  return line;
}

std::string Outputs(const fs::path& dir) {
  return ReadFile(dir / "trace.csv") + ReadFile(dir / "tuned.yaml") + ReadFile(dir / "tune.json");
}

size_t Lines(const fs::path& file) {
  std::ifstream in(file);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(TuneCommand, ReproducesItselfAndResumesAfterAKill) {
  TempDir dir("tune_cli");
  const fs::path whole = dir.path() / "whole";
  const Outcome first = RunMmbench(Line(Tune(whole, "3")));
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_EQ(Lines(whole / "trace.csv"), 31u);  // the header and 30 evaluations
  // another seed, another global search
  ASSERT_EQ(RunMmbench(Line(Tune(dir.path() / "other", "4"))).code, 0);
  EXPECT_NE(ReadFile(dir.path() / "other" / "trace.csv"), ReadFile(whole / "trace.csv"));

  // killed once its trace holds 8 evaluations, then run again
  const fs::path killed = dir.path() / "killed";
  const fs::path trace = dir.path() / ".killed.mmbench-partial" / "trace.csv";
  const pid_t pid = SpawnMmbench(Tune(killed, "3"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (Lines(trace) < 9 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "it ended before the kill";
  const size_t done = Lines(trace) - 1;
  ASSERT_GE(done, 8u);
  EXPECT_FALSE(fs::exists(killed));
  const Outcome resumed = RunMmbench(Line(Tune(killed, "3")));
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("(" + std::to_string(done) + " evaluations resumed)"),
            std::string::npos)
      << resumed.output;
  EXPECT_EQ(Outputs(killed), Outputs(whole));
  EXPECT_FALSE(fs::exists(dir.path() / ".killed.mmbench-partial"));

  // the tuned fragment run at the training seed scores what the trace says of its point
  const nlohmann::json tune = nlohmann::json::parse(ReadFile(whole / "tune.json"));
  std::vector<std::string> run = {"run",    kLow,
                                  "--seed", "1000001",
                                  "--with", (whole / "tuned.yaml").string(),
                                  "--out",  (dir.path() / "run").string()};
  run.insert(run.end(), kShort.begin(), kShort.end());
  const Outcome ran = RunMmbench(Line(run));
  const nlohmann::json metrics = nlohmann::json::parse(ReadFile(dir.path() / "run/metrics.json"));
  const double objective = tune["objective"]["tuned"];
  ASSERT_EQ(metrics["status"]["state"], "ok") << ran.output;  // C4 tuned on this wipe ends ok
  if (metrics["status"]["state"] == "ok") {
    EXPECT_EQ(ran.code, 0) << ran.output;
    EXPECT_DOUBLE_EQ(metrics["force"]["rmse"].get<double>(), objective);
  } else {
    EXPECT_GE(objective, 10.0);  // the penalty
  }

  // an ablation's column of the tuned C4 beside the published one, its values recorded
  std::vector<std::string> ablation = {"ablation", kLow, "--controllers", "C4", "--seeds", "1",
                                       "--variant", "C4_tuned=" + (whole / "tuned.yaml").string(),
                                       "--timeseries", "none", "--out",
                                       (dir.path() / "ablation").string()};
  ablation.insert(ablation.end(), kShort.begin(), kShort.end());
  const Outcome table = RunMmbench(Line(ablation));
  ASSERT_EQ(table.code, 0) << table.output;
  EXPECT_NE(table.output.find("| C4_tuned |"), std::string::npos) << table.output;
  const std::string variant = ReadFile(dir.path() / "ablation/variants/C4_tuned.txt");
  EXPECT_NE(variant.find("control.controller=C4\n"), std::string::npos) << variant;
  EXPECT_NE(variant.find("task.K_f=[0, "), std::string::npos) << variant;
  EXPECT_TRUE(fs::exists(dir.path() / "ablation/runs/low_dynamic/C4_tuned/seed_1/metrics.json"));
}

TEST(TuneCommand, RefusesBadBudgetsAndRangesNamingTheOption) {
  TempDir dir("tune_cli_bad");
  const std::string out = " --out " + (dir.path() / "o").string();
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"C4 --budget 0", "--budget"},
           {"C4 --budget 57 --train-seeds 1",
            "57 runs are 28 evaluations of 2 training runs; the 5 dimensions of C4 need at least "
            "29 (58 runs)"},
           {"C1 --budget 100",
            "100 runs are 25 evaluations of 4 training runs; the 7 dimensions "
            "of C1 need at least 39 (156 runs)"},
           {"C4 --budget 60 --range task.K_f[1]=3:2", "--range task.K_f[1]=3:2"},
           {"C4 --budget 60 --penalty -1", "--penalty"},
           {"C4 --budget 60 --train-seeds 0", "--train-seeds"},
           {"C9 --budget 60", "unknown value 'C9'"},
           {"joint_pd --budget 60", "controller 'joint_pd' declares nothing to tune"},
       }) {
    const Outcome o = RunMmbench("tune " + args + out);
    EXPECT_EQ(o.code, 2) << args << o.output;
    EXPECT_NE(o.output.find(message), std::string::npos) << args << o.output;
    EXPECT_FALSE(fs::exists(dir.path() / "o")) << args;
  }
}

}  // namespace
