// A sweep of many very short runs through 2 shards (one process each, --jobs 1) and a merge, at
// each grid size asked: the peak memory of each process (getrusage of the children), CPU time
// per run and what of it is outside the runs' simulated steps (loading, scenes, hashes, metrics,
// records, summaries), and the merge's time. A benchmark, not a test:
//   build/benchmarks/sweep_scale [runs ...]     (default 1000 10000; MMBENCH=path: another build)
// Each grid point has 10 seeds of one controller, so the grid points grow with the runs. It fails
// when a process fails or the merged summary lacks an ok run, never on a time; a size whose
// records the temporary folder has no room for is skipped, saying so.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct Child {
  double wall_s = 0.0, cpu_s = 0.0, peak_mb = 0.0;
};

pid_t Spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t quiet;  // the progress lines stay out of the report
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &quiet, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("cannot start " + args[0]);
  }
  posix_spawn_file_actions_destroy(&quiet);
  return pid;
}

Child Wait(pid_t pid, std::chrono::steady_clock::time_point start) {
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("mmbench failed");
  const auto seconds = [](timeval t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
          seconds(usage.ru_utime) + seconds(usage.ru_stime), usage.ru_maxrss / 1024.0};
}

constexpr double kDuration = 0.01;  // s, simulated by each run

// the mean time of the runs' simulated steps (physics, controller, recording: the loop's time,
// the run's duration over its realtime_factor) over up to 1000 of them
double EpisodeSeconds(const fs::path& shard) {
  double sum = 0.0;
  int n = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(shard / "runs")) {
    if (n == 1000) break;
    std::ifstream in(e.path() / "metrics.json");
    sum += kDuration / nlohmann::json::parse(in).at("timing").at("realtime_factor").get<double>();
    ++n;
  }
  return n ? sum / n : 0.0;
}

// the merged summary's rows whose status is ok: every run's, when the sweep did what it asked
size_t OkRows(const fs::path& merged) {
  std::ifstream in(merged / "summary.csv");
  std::string line;
  std::getline(in, line);  // the head: index,id,controller,seed_index,seed,<axis>,status,...
  size_t ok = 0;
  while (std::getline(in, line)) {
    size_t at = 0;
    for (int field = 0; field < 6 && at != std::string::npos; ++field) {
      at = line.find(',', at);
      if (at != std::string::npos) ++at;
    }
    ok += at != std::string::npos && line.compare(at, 3, "ok,") == 0;
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  const char* other = std::getenv("MMBENCH");
  const std::string mmbench = other ? other : MMBENCH_BINARY;
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::stoi(argv[i]));
  if (sizes.empty()) sizes = {1000, 10000};
  const int seeds = 10, shards = 2;

  std::printf("%8s %7s %12s %10s %11s %11s %11s %9s %12s\n", "runs", "points", "shard peak",
              "shard wall", "CPU/run", "episode", "outside", "merge", "merge peak");
  for (const int runs : sizes) {
    const fs::path dir =
        fs::temp_directory_path() / ("mmbench_sweep_scale_" + std::to_string(runs));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const int points = std::max(1, runs / seeds);
    // the records of the shards and of the merge: about 22 KB a run on ext4
    const double needed_gb = 30e3 * points * seeds / 1e9;
    const double free_gb = fs::space(dir).available / 1e9;
    if (free_gb < needed_gb) {
      std::printf("%8d skipped: needs about %.1f GB free in %s, has %.1f GB\n", points * seeds,
                  needed_gb, dir.c_str(), free_gb);
      fs::remove_all(dir);
      continue;
    }
    const std::string file = (dir / "scale.yaml").string();
    std::ofstream(file) << "name: scale\nscenario: " << MMBENCH_SOURCE_DIR
                        << "/scenarios/paper/low_dynamic.yaml\ncontrollers: [C1]\nseeds: " << seeds
                        << "\nseed: 1\nset: [duration=" << kDuration << "]\naxes:\n"
                        << "  - {key: wall.stiffness, range: {from: 1000, to: 5000, steps: "
                        << points << "}}\n";

    const auto start = std::chrono::steady_clock::now();
    std::vector<pid_t> pids;
    for (int k = 1; k <= shards; ++k) {
      pids.push_back(Spawn({mmbench, "sweep", file, "--jobs", "1", "--shard",
                            std::to_string(k) + "/" + std::to_string(shards), "--out",
                            (dir / ("shard" + std::to_string(k))).string()}));
    }
    Child worst;
    double cpu = 0.0;
    for (pid_t pid : pids) {
      const Child c = Wait(pid, start);
      worst.peak_mb = std::max(worst.peak_mb, c.peak_mb);
      worst.wall_s = std::max(worst.wall_s, c.wall_s);
      cpu += c.cpu_s;
    }
    const double episode = EpisodeSeconds(dir / "shard1");
    const auto merge_start = std::chrono::steady_clock::now();
    std::vector<std::string> merge = {mmbench, "merge"};
    for (int k = 1; k <= shards; ++k)
      merge.push_back((dir / ("shard" + std::to_string(k))).string());
    merge.insert(merge.end(), {"--out", (dir / "merged").string()});
    const Child m = Wait(Spawn(merge), merge_start);
    const int total = points * seeds;
    if (const size_t ok = OkRows(dir / "merged"); ok != static_cast<size_t>(total)) {
      std::fprintf(stderr, "sweep_scale: the merged summary has %zu ok runs of %d\n", ok, total);
      return 1;
    }
    std::printf("%8d %7d %9.0f MB %8.1f s %8.2f ms %8.2f ms %8.2f ms %7.1f s %9.0f MB\n", total,
                points, worst.peak_mb, worst.wall_s, 1e3 * cpu / total, 1e3 * episode,
                1e3 * (cpu / total - episode), m.wall_s, m.peak_mb);
    std::fflush(stdout);
    fs::remove_all(dir);
  }
  return 0;
}
