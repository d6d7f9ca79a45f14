#include "sim/episode.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "scenario/load.h"
#include "sim/base_command.h"
#include "sim/plant_io.h"

namespace mmbench {
namespace {

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// a reason when the state is no longer physical, else ""
std::string Divergence(const mjModel* m, const mjData* d) {
  if (d->warning[mjWARN_BADQACC].number > 0)
    return "MuJoCo: bad acceleration (unstable simulation)";
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return "non-finite position";
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) return "non-finite velocity";
  }
  return "";
}

}  // namespace

EpisodeResult RunEpisode(const Scene& scene, const NominalModel& nominal, const Scenario& s,
                         Controller& controller, Timeseries* record) {
  const mjModel* m = scene.model();
  const SceneIndex& x = scene.index();
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  mjData* d = data.get();

  // initial state: arm at initial_q, base and wall at rest
  for (int i = 0; i < SceneIndex::kArmDof; ++i) d->qpos[x.arm_qpos[i]] = s.robot.initial_q[i];
  mj_forward(m, d);

  ControllerContext context;
  context.model = &nominal;
  context.X_BA = scene.X_BA();
  context.torque_limit = scene.TorqueLimits();
  context.q_initial =
      Eigen::Map<const Eigen::VectorXd>(s.robot.initial_q.data(), SceneIndex::kArmDof);
  context.period = s.control.period;
  controller.Configure(context);

  PlantIo io(scene, s.sensors, s.seed);
  MeasuredState measured;
  measured.Resize(SceneIndex::kArmDof);
  io.Measure(d, measured);
  controller.Reset(measured);

  // until the task references exist, the reference is the initial tool pose
  TaskReference reference;
  for (int k = 0; k < 3; ++k) reference.p(k) = d->site_xpos[3 * x.site_tool + k];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) reference.R(r, c) = d->site_xmat[9 * x.site_tool + 3 * r + c];
  }

  const int control_every = StepsPerControl(s);
  const int record_every =
      static_cast<int>(std::lround(s.output.record_period / s.physics.timestep));
  const long steps = std::lround(s.duration / s.physics.timestep);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(SceneIndex::kArmDof);

  EpisodeResult result;
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    mj_step1(m, d);
    if (k % control_every == 0) {
      io.Measure(d, measured);
      controller.Update(measured, reference, tau);
      io.ApplyTorques(tau, d);
      ++result.control_ticks;
    }
    io.CommandBase(BaseVelocityCommand(s.base.motion, d->time), d);
    if (record && k % record_every == 0) record->Record(scene, s.wall, d);
    const double t = d->time;  // MuJoCo resets mjData when it finds a bad acceleration
    mj_step2(m, d);
    ++result.physics_steps;
    const std::string reason = Divergence(m, d);
    if (!reason.empty()) {
      result.status = {"diverged", t, reason};
      break;
    }
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.realtime_factor = result.wall_seconds > 0.0
                               ? result.physics_steps * s.physics.timestep / result.wall_seconds
                               : 0.0;
  return result;
}

}  // namespace mmbench
