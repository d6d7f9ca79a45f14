// Where a run's time goes, in one process and one go: bare mj_step on the scene, the closed loop
// of every controller, `run` without and with its time series written, and one ablation run, on
// the paper's high-dynamic scenario; each against bare mj_step, with MuJoCo's own profile of
// the physics stages. A benchmark, not a test; run it on an idle machine:
//   build/benchmarks/speed [scenario]
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "batch/batch.h"
#include "controllers/registry.h"
#include "metrics/metrics.h"
#include "record/output_dir.h"
#include "record/timeseries.h"
#include "scenario/load.h"
#include "scene/scene.h"
#include "sim/episode.h"
#include "sim/run_scenario.h"

namespace {

using namespace mmbench;
using Clock = std::chrono::steady_clock;

// MuJoCo's timers read this clock (microseconds)
mjtNum Microseconds() {
  return std::chrono::duration<double, std::micro>(Clock::now().time_since_epoch()).count();
}

// the physics stages of MuJoCo's profile, per step (us)
constexpr std::array<std::pair<int, const char*>, 8> kStages = {{
    {mjTIMER_POS_KINEMATICS, "kinematics"},
    {mjTIMER_POS_INERTIA, "inertia"},
    {mjTIMER_POS_COLLISION, "collision"},
    {mjTIMER_POS_MAKE, "make constr."},
    {mjTIMER_VELOCITY, "velocity"},
    {mjTIMER_ACTUATION, "actuation"},
    {mjTIMER_ACCELERATION, "acceleration"},
    {mjTIMER_CONSTRAINT, "constraint"},
}};

struct Profile {
  std::array<double, mjNTIMER> duration{};
  long steps = 0;
};

// keeps the last profile of the episode's mjData
class ProfileObserver : public EpisodeObserver {
 public:
  void OnStep(const mjData* d, const TaskReference&) override {
    for (int i = 0; i < mjNTIMER; ++i) profile.duration[i] = d->timer[i].duration;
    ++profile.steps;
  }
  Profile profile;
};

void Row(const char* name, double seconds, long steps, double bare_us, const Profile* p) {
  const double us = 1e6 * seconds / steps;
  std::printf("%-26s %9.2f %8.2f %9.1f", name, us, bare_us > 0.0 ? us / bare_us : 1.0,
              steps * 0.001 / seconds);
  if (p && p->steps) {
    for (const auto& [timer, label] : kStages) std::printf(" %7.2f", p->duration[timer] / p->steps);
  }
  std::printf("\n");
}

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file =
      argc > 1 ? argv[1] : std::string(MMBENCH_SOURCE_DIR) + "/scenarios/paper/high_dynamic.yaml";
  mjcb_time = Microseconds;
  Scenario s = LoadScenario(file, {"control.controller=C1"});
  const Scene scene(s);
  const NominalModel nominal = MakeNominalModel(s);
  const long steps = std::lround(s.duration / s.physics.timestep);
  std::printf("%s, %.0f s, %ld physics steps of %.0f ms; MuJoCo's stages in us per step\n",
              s.name.c_str(), s.duration, steps, 1e3 * s.physics.timestep);
  std::printf("%-26s %9s %8s %9s", "stage", "us/step", "x bare", "x real");
  for (const auto& [timer, label] : kStages) std::printf(" %7.7s", label);
  std::printf("\n");

  // bare mj_step from the start pose, no control
  mjData* d = mj_makeData(scene.model());
  for (int i = 0; i < scene.index().arm_joints(); ++i) {
    d->qpos[scene.index().arm_qpos[i]] = s.robot.initial_q[i];
  }
  mj_forward(scene.model(), d);
  for (int i = 0; i < mjNTIMER; ++i) d->timer[i] = {0.0, 0};
  auto start = Clock::now();
  for (long k = 0; k < steps; ++k) mj_step(scene.model(), d);
  const double bare = Seconds(start);
  Profile bare_profile;
  for (int i = 0; i < mjNTIMER; ++i) bare_profile.duration[i] = d->timer[i].duration;
  bare_profile.steps = steps;
  mj_deleteData(d);
  const double bare_us = 1e6 * bare / steps;
  Row("bare mj_step", bare, steps, 0.0, &bare_profile);

  // every controller's closed loop, recording nothing
  for (const std::string& id : ControllerIds()) {
    Scenario c = s;
    c.control.controller = id;
    const std::unique_ptr<Controller> controller = MakeController(id, c);
    ProfileObserver observer;
    start = Clock::now();
    const EpisodeResult r = RunEpisode(scene, nominal, c, *controller, nullptr, &observer);
    Row(("closed loop " + id).c_str(), Seconds(start), r.physics_steps, bare_us, &observer.profile);
  }

  // `run`: the episode recorded and its metrics, without and with timeseries.csv written
  const std::filesystem::path tmp =
      std::filesystem::temp_directory_path() / ("mmbench_speed_" + std::to_string(getpid()));
  std::filesystem::create_directories(tmp);
  for (const bool csv : {false, true}) {
    start = Clock::now();
    Timeseries record;
    const EpisodeResult r = RunScenario(scene, s, &record);
    const RunMetrics metrics = ComputeMetrics(record, s, r);
    if (csv) record.WriteCsv((tmp / "timeseries.csv").string());
    Row(csv ? "run, time series written" : "run, no time series", Seconds(start), r.physics_steps,
        bare_us, nullptr);
    if (!metrics.status.ok()) std::printf("  (the run ended %s)\n", metrics.status.state.c_str());
  }

  // one ablation run: the batch machinery on one thread, metrics.json written
  {
    OutputDir out((tmp / "ablation").string(), {"ablation", true});
    RunSpec spec;
    spec.scenario = s;
    spec.dir = "runs/one";
    start = Clock::now();
    const std::vector<RunOutcome> outcomes = RunBatch({s}, {spec}, 1, out, nullptr);
    Row("ablation run", Seconds(start), steps, bare_us, nullptr);
  }
  std::filesystem::remove_all(tmp);
  return 0;
}
