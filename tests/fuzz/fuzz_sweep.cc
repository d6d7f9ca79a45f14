// Fuzz target: a sweep file (LoadSweep), written where the sweep files of scenarios/sweeps/ lie
// (beside links to the rest of scenarios/, which they name), and the runs of a sweep it accepts
// (SweepRunAt, when there are at most 10^5): every run id is unique and filesystem-safe.
#include <filesystem>
#include <set>

#include "batch/sweep.h"
#include "fuzz/fuzz_target.h"
#include "support/cli.h"

namespace fs = std::filesystem;

namespace {

// a temporary copy of scenarios/, made of links, with an empty sweeps/ into which inputs go
fs::path SweepDir() {
  static const mmbench::testing::TempDir root("fuzz_sweep");
  static const fs::path dir = [] {
    for (const auto& e : fs::directory_iterator(std::string(MMBENCH_SOURCE_DIR) + "/scenarios"))
      if (e.path().filename() != "sweeps")
        fs::create_symlink(e.path(), root.path() / e.path().filename());
    fs::create_directory(root.path() / "sweeps");
    return root.path() / "sweeps";
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mmbench;
  const std::string path = (SweepDir() / "fuzz.yaml").string();
  testing::WriteFile(path, fuzz::Text(data, size));
  Sweep sweep;
  if (!fuzz::Accepts([&] { sweep = LoadSweep(path); })) return 0;
  double runs = double(sweep.controllers.size()) * sweep.seeds;
  for (const SweepAxis& a : sweep.axes) runs *= double(a.values.size());
  if (runs > 1e5) return 0;
  std::set<std::string> ids;
  if (double(SweepRunCount(sweep)) != runs) fuzz::Fail("SweepRunCount is not the grid's");
  for (size_t i = 0; i < SweepRunCount(sweep); ++i) {
    const SweepRun r = SweepRunAt(sweep, i);
    if (r.index != i)
      fuzz::Fail("run " + std::to_string(i) + " has the index " + std::to_string(r.index));
    if (!ids.insert(r.id).second) fuzz::Fail("two runs with the id " + r.id);
    if (r.id.find_first_not_of(
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") !=
            std::string::npos ||
        r.id.find("..") != std::string::npos)
      fuzz::Fail("a run id that is not filesystem-safe: " + r.id);
  }
  if (double(ids.size()) != runs)
    fuzz::Fail("SweepRunAt gives " + std::to_string(ids.size()) + " runs, not the grid's");
  return 0;
}
