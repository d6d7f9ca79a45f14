// Inputs the binary refuses: exit code 2, a message naming the file or the option (or the --set
// assignment), and nothing written, in the output folder or anywhere else.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "support/cli.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;

const std::string kSource = MMBENCH_SOURCE_DIR;
const std::string kHold = kSource + "/scenarios/hold.yaml";

// every path below `dir`, relative to it
std::set<std::string> Tree(const fs::path& dir) {
  std::set<std::string> paths;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    paths.insert(fs::relative(e.path(), dir).string());
  }
  return paths;
}

struct Refusal {
  const char* name;
  std::string args;                   // {d}: the test's folder, which holds the inputs below
  std::vector<std::string> expected;  // in the message
};

// the inputs: an empty, a blank and a comment-only file, a folder of a scenario, a scenario
// whose name is a path, and a sweep over it; the outputs would go to {d}/deep/er/out
class RefusedInputTest : public ::testing::TestWithParam<Refusal> {};

TEST_P(RefusedInputTest, ExitsTwoNamingItAndWritesNothing) {
  const Refusal& c = GetParam();
  const testing::TempDir temp(std::string("refused_") + c.name);
  const fs::path& d = temp.path();
  testing::WriteFile(d / "empty.yaml", "");
  testing::WriteFile(d / "blank.yaml", "  \n\t\n\n");
  testing::WriteFile(d / "comments.yaml", "# a scenario\n   # to come\n");
  testing::WriteFile(d / "folder/hold.yaml", "duration: 0.1\n");
  testing::WriteFile(d / "evil.yaml", "name: ../../../escape/evil\nduration: 0.1\n");
  testing::WriteFile(d / "evil_sweep.yaml",
                     "name: s\nscenario: evil.yaml\ncontrollers: [C4]\n"
                     "axes:\n  - {key: wall.stiffness, values: [1000]}\n");
  fs::create_directories(d / "deep/er");
  const std::set<std::string> before = Tree(d);

  const auto in_d = [&](std::string text) {
    for (size_t at; (at = text.find("{d}")) != std::string::npos;) text.replace(at, 3, d.string());
    return text;
  };
  const std::string args = in_d(c.args);
  const testing::Outcome r = testing::RunMmbench(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  for (const std::string& e : c.expected) {
    EXPECT_NE(r.output.find(in_d(e)), std::string::npos) << "'" << e << "' in: " << r.output;
  }
  EXPECT_EQ(Tree(d), before) << args << "\n" << r.output;
  EXPECT_FALSE(fs::exists(d / ".." / "escape"));
}

const std::string kOut = " --out {d}/deep/er/out";
const std::string kUrdf = " " + kSource + "/models/ur5e_nominal.urdf";
const std::string kSweep = " " + kSource + "/scenarios/sweeps/smoke.yaml";

INSTANTIATE_TEST_SUITE_P(
    Files, RefusedInputTest,
    ::testing::Values(
        Refusal{"RunFolder", "run {d}/folder" + kOut, {"{d}/folder", "is a folder"}},
        Refusal{"RunEmpty", "run {d}/empty.yaml" + kOut, {"empty.yaml", "is empty"}},
        Refusal{"RenderBlank", "render {d}/blank.yaml" + kOut, {"blank.yaml", "is empty"}},
        Refusal{"ValidateComments", "validate {d}/comments.yaml", {"comments.yaml", "is empty"}},
        Refusal{"ValidateFolder", "validate {d}/folder", {"{d}/folder", "is a folder"}},
        Refusal{"AblationFolder", "ablation {d}/folder --seeds 1" + kOut, {"is a folder"}},
        Refusal{"CouplingEmpty", "coupling {d}/empty.yaml" + kOut, {"empty.yaml", "is empty"}},
        Refusal{"SweepFolder", "sweep {d}/folder" + kOut, {"is a folder, not a sweep file"}},
        Refusal{"SweepEmpty", "sweep {d}/empty.yaml" + kOut, {"the sweep file is empty"}}),
    [](const auto& info) { return std::string(info.param.name); });

// the name of a scenario names its folders (ablation: runs/<name>/, scenarios/<name>.resolved.yaml)
INSTANTIATE_TEST_SUITE_P(
    Names, RefusedInputTest,
    ::testing::Values(
        Refusal{"AblationNameIsAPath",
                "ablation {d}/evil.yaml --seeds 1 --controllers C4" + kOut,
                {"evil.yaml:1:7: name: must be", "got '../../../escape/evil'"}},
        Refusal{"RunNameIsAPath", "run {d}/evil.yaml" + kOut, {"evil.yaml:1:7: name:"}},
        Refusal{"SetNameToAPath",
                "ablation " + kHold + " --seeds 1 --set name=../../../escape/evil" + kOut,
                {"command line (--set name=../../../escape/evil): name: must be"}},
        Refusal{"SweepOverANameThatIsAPath",
                "sweep {d}/evil_sweep.yaml" + kOut,
                {"evil_sweep.yaml:2:11: scenario: name: must be"}},
        Refusal{"ValidateNameIsAPath", "validate {d}/evil.yaml", {"evil.yaml:1:7: name:"}}),
    [](const auto& info) { return std::string(info.param.name); });

// command-line numbers: CLI11's usage error, which names the option
INSTANTIATE_TEST_SUITE_P(
    Numbers, RefusedInputTest,
    ::testing::Values(
        Refusal{"RunNegativeSeed", "run " + kHold + " --seed -1" + kOut, {"--seed", "'-1'"}},
        Refusal{"RunStopAndGoWithoutRoomForItsRamps",
                "run " + kSource + "/scenarios/stress/stop_go.yaml" +
                    " --set base.motion.stop_go_period=0.5" + kOut,
                {"command line (--set base.motion.stop_go_period=0.5): base.motion.stop_go_period: "
                 "must be 0 or at least 4 forward_speed / forward_accel (1 s)",
                 "got 0.5 s"}},
        Refusal{"RunFractionalSeed", "run " + kHold + " --seed 1.5" + kOut, {"--seed", "'1.5'"}},
        Refusal{"RenderSeedBeyond64Bits",
                "render " + kHold + " --seed 18446744073709551616" + kOut,
                {"--seed"}},
        Refusal{"CouplingNegativeSeed", "coupling " + kHold + " --seed -1" + kOut, {"--seed"}},
        Refusal{"AblationNoSeeds", "ablation " + kHold + " --seeds 0" + kOut, {"--seeds"}},
        Refusal{"AblationNegativeSeeds", "ablation " + kHold + " --seeds -3" + kOut, {"--seeds"}},
        Refusal{"AblationNoJobs", "ablation " + kHold + " --jobs 0" + kOut, {"--jobs", "'0'"}},
        Refusal{"AblationNegativeJobs", "ablation " + kHold + " --jobs -1" + kOut, {"--jobs"}},
        Refusal{"SweepFractionalJobs", "sweep" + kSweep + " --jobs 1.5" + kOut, {"--jobs"}},
        Refusal{
            "RunNoTimeLimit", "run " + kHold + " --time-limit 0" + kOut, {"--time-limit", "'0'"}},
        Refusal{"RunNegativeTimeLimit",
                "run " + kHold + " --time-limit -5" + kOut,
                {"--time-limit", "'-5'"}},
        Refusal{"AblationNanTimeLimit",
                "ablation " + kHold + " --seeds 1 --time-limit nan" + kOut,
                {"--time-limit", "'nan'"}},
        Refusal{"SweepInfiniteTimeLimit",
                "sweep" + kSweep + " --time-limit inf" + kOut,
                {"--time-limit", "'inf'"}},
        Refusal{"SweepShardZero", "sweep" + kSweep + " --shard 0/2" + kOut, {"--shard", "0/2"}},
        Refusal{"SweepShardBeyond", "sweep" + kSweep + " --shard 3/2" + kOut, {"--shard", "3/2"}},
        Refusal{"RenderNoFps", "render " + kHold + " --fps 0" + kOut, {"--fps"}},
        Refusal{"RunRenderNegativeFps", "run " + kHold + " --render --fps -30" + kOut, {"--fps"}},
        Refusal{"RenderEmptySize", "render " + kHold + " --size 0x0" + kOut, {"--size"}},
        Refusal{"RenderHugeSize", "render " + kHold + " --size 99999x10" + kOut, {"--size"}},
        Refusal{"RenderFromBeforeZero", "render " + kHold + " --from -1" + kOut, {"--from"}},
        Refusal{"RenderToAfterTheEnd", "render " + kHold + " --to 1e9" + kOut, {"--to"}},
        Refusal{"RenderFromAfterTo", "render " + kHold + " --from 3 --to 2" + kOut, {"--from"}},
        Refusal{"RenderCompositeOutside",
                "render " + kHold + " --composite 1,99" + kOut,
                {"--composite"}},
        Refusal{"ViewNoSpeed", "view " + kHold + " --speed 0", {"--speed", "'0'"}},
        Refusal{"ViewFramesAlone", "view " + kHold + " --frames 3", {"--frames", "--screenshot"}},
        Refusal{"ViewNoFrames",
                "view " + kHold + " --screenshot {d}/deep/er/a.png --frames 0",
                {"--frames", "'0'"}},
        Refusal{"ViewBadSize", "view " + kHold + " --size 0x0", {"--size"}},
        Refusal{"ViewReplayAndScenario", "view " + kHold + " --replay {d}", {"--replay"}},
        Refusal{"ViewNothing", "view", {"scenario", "--replay"}},
        Refusal{"ImportBaseMountFar",
                "import-urdf" + kUrdf + " --base-mount 0,0,5" + kOut,
                {"--base-mount", "'5'"}},
        Refusal{"ImportBaseMountNan",
                "import-urdf" + kUrdf + " --base-mount nan,0,0" + kOut,
                {"--base-mount", "'nan'"}},
        Refusal{"ImportInitialQOutside",
                "import-urdf" + kUrdf + " --initial-q 0,0,0,0,0,7" + kOut,
                {"--initial-q", "'7'"}},
        Refusal{"ImportInitialQCount",
                "import-urdf" + kUrdf + " --initial-q 0,0" + kOut,
                {"--initial-q", "needs 6 values"}}),
    [](const auto& info) { return std::string(info.param.name); });

// --set: the message names the assignment, list elements included
INSTANTIATE_TEST_SUITE_P(
    Sets, RefusedInputTest,
    ::testing::Values(
        Refusal{"SetOutOfRange",
                "run " + kHold + " --set wall.stiffness=-1" + kOut,
                {"command line (--set wall.stiffness=-1): wall.stiffness: must be >= 1"}},
        Refusal{
            "SetListElementOutOfRange",
            "run " + kHold + " --set 'task_control.K_d[2]=-5'" + kOut,
            {"command line (--set task_control.K_d[2]=-5): task_control.K_d: [2] must be >= 0"}},
        Refusal{"SetIndexBeyondTheList",
                "run " + kHold + " --set 'task_control.K_d[6]=1'" + kOut,
                {"command line (--set task_control.K_d[6]=1)", "index 6 is out of range",
                 "'task_control.K_d' has 6 elements"}},
        Refusal{"SetIndexIntoAMapList",
                "ablation " + kHold + " --seeds 1 --set 'task_control.G_f2[6].num=[1]'" + kOut,
                {"--set task_control.G_f2[6].num=[1]", "'task_control.G_f2' has 6 elements"}},
        Refusal{"SetIndexIntoANumber",
                "run " + kHold + " --set 'duration[0]=1'" + kOut,
                {"--set duration[0]=1", "'duration' is not a list"}},
        Refusal{"SetBadIndex",
                "run " + kHold + " --set 'task_control.K_d[-1]=1'" + kOut,
                {"--set task_control.K_d[-1]=1", "an index is [0], [1], ..."}}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace mmbench
