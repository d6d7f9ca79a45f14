// Faults: mmbench ablation and mmbench sweep SIGKILLed at moments drawn from a seeded generator,
// each kill followed by the same command, end with the summaries of an uninterrupted run, byte
// for byte, and leave no staging folder behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

#include "support/cli.h"

namespace {

namespace fs = std::filesystem;
using mmbench::testing::Outcome;
using mmbench::testing::ReadFile;
using mmbench::testing::RunMmbench;
using mmbench::testing::SpawnMmbench;
using mmbench::testing::TempDir;
using mmbench::testing::WriteFile;
using Clock = std::chrono::steady_clock;

const std::string kLow = std::string(MMBENCH_SOURCE_DIR) + "/scenarios/paper/low_dynamic.yaml";

// the summary files of an output folder (those of `files` and every file of `folders`), as text
std::string Summaries(const fs::path& dir, const std::vector<std::string>& files,
                      const std::vector<std::string>& folders) {
  std::vector<fs::path> paths;
  for (const std::string& f : files) paths.push_back(dir / f);
  for (const std::string& f : folders) {
    for (const fs::directory_entry& e : fs::directory_iterator(dir / f)) paths.push_back(e.path());
  }
  std::sort(paths.begin(), paths.end());
  std::string text;
  for (const fs::path& p : paths) {
    text += "== " + p.lexically_relative(dir).string() + "\n" + ReadFile(p);
  }
  return text;
}

// the runs/**/metrics.json under `staging`
int FinishedRuns(const fs::path& staging) {
  int n = 0;
  if (!fs::exists(staging / "runs")) return 0;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(staging / "runs")) {
    n += e.path().filename() == "metrics.json";
  }
  return n;
}

struct Command {
  std::vector<std::string> args;            // without --out
  std::vector<std::string> files, folders;  // its summaries
  bool resumes_complete = false;            // the same command into its complete folder resumes it
};

std::string Join(const std::vector<std::string>& args) {
  std::string line;
  for (const std::string& a : args) line += " " + a;
  return line;
}

// Runs `c` into fresh folders, each killed up to 4 times at random moments and then run to its
// end, until `kills` SIGKILLs have landed; every folder ends with the uninterrupted summaries.
void KillAndResume(const Command& c, const fs::path& dir, int kills, std::mt19937& random) {
  const fs::path whole = dir / "whole";
  const auto t0 = Clock::now();
  const Outcome reference = RunMmbench(Join(c.args) + " --out " + whole.string());
  ASSERT_EQ(reference.code, 0) << reference.output;
  const auto duration = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t0);
  const std::string expected = Summaries(whole, c.files, c.folders);
  // moments from the start to a little past the uninterrupted run's end
  std::uniform_int_distribution<int> moment(0, static_cast<int>(duration.count() * 11 / 10));

  int landed = 0;
  for (int round = 0; landed < kills; ++round) {
    ASSERT_LT(round, 3 * kills) << "the kills seldom landed";
    const fs::path out = dir / ("round" + std::to_string(round));
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"--out", out.string()});
    bool complete = false;
    for (int attempt = 0; attempt < 4 && !complete; ++attempt) {
      const int ms = moment(random);
      SCOPED_TRACE("round " + std::to_string(round) + ", killed after " + std::to_string(ms) +
                   " ms");
      const pid_t pid = SpawnMmbench(args);
      std::this_thread::sleep_for(std::chrono::milliseconds(ms));
      kill(pid, SIGKILL);
      int status = 0;
      ASSERT_EQ(waitpid(pid, &status, 0), pid);
      if (WIFSIGNALED(status)) {
        ++landed;
        // the folder appears complete or not at all; once there, an ablation refuses to run
        // into it again
        if (fs::exists(out)) {
          EXPECT_TRUE(fs::exists(out / ".mmbench-output"));
          EXPECT_EQ(Summaries(out, c.files, c.folders), expected);
          complete = !c.resumes_complete;
        }
      } else {
        ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
        complete = true;
      }
    }
    if (!complete) {
      // the runs that the killed processes finished are kept, not run again
      const int finished = FinishedRuns(dir / ("." + out.filename().string() + ".mmbench-partial"));
      const Outcome end = RunMmbench(Join(args));
      ASSERT_EQ(end.code, 0) << end.output;
      if (finished > 0) {
        EXPECT_NE(end.output.find("(" + std::to_string(finished) + " already done)"),
                  std::string::npos)
            << end.output;
      }
    }
    EXPECT_EQ(Summaries(out, c.files, c.folders), expected) << out;
    EXPECT_TRUE(fs::exists(out / ".mmbench-output")) << out;
  }
  // nothing left beside the folders: no staging folder, nothing aside
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "whole" || name.rfind("round", 0) == 0 || name == "sweep.yaml") << name;
  }
}

TEST(Faults, KilledAblationsAndSweepsResumeToTheUninterruptedResult) {
  std::mt19937 random(20261215);
  {
    const TempDir dir("kill_ablation");
    const Command ablation{{"ablation", kLow, "--controllers", "C1,C4", "--seeds", "3", "--jobs",
                            "2", "--set", "duration=0.3"},
                           {"summary.json", "table.md", "table.csv", "table.tex"},
                           {},
                           false};
    KillAndResume(ablation, dir.path(), 12, random);
  }
  {
    const TempDir dir("kill_sweep");
    const fs::path file = dir.path() / "sweep.yaml";
    WriteFile(file, "name: kill\nscenario: " + kLow +
                        "\ncontrollers: [C1, C4]\nseeds: 2\nset: [duration=0.3]\naxes:\n"
                        "  - {key: wall.stiffness, values: [1000, 5000]}\n");
    const Command sweep{
        {"sweep", file.string(), "--jobs", "2"}, {"summary.csv", "summary.json"}, {"tables"}, true};
    KillAndResume(sweep, dir.path(), 12, random);
  }
}

}  // namespace
