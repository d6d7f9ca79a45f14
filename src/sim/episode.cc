#include "sim/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "scenario/load.h"
#include "sim/base_command.h"
#include "sim/plant_io.h"
#include "sim/task_reference.h"
#include "sim/wall_contact.h"

namespace mmbench {
namespace {

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// a reason when the state is no longer physical or the tool has run away, else ""
std::string Divergence(const mjModel* m, const mjData* d, const Scene& scene,
                       const TaskReference& reference, double runaway) {
  if (d->warning[mjWARN_BADQACC].number > 0)
    return "MuJoCo: bad acceleration (unstable simulation)";
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return "non-finite position";
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) return "non-finite velocity";
  }
  const Eigen::Vector3d p(d->site_xpos + 3 * scene.index().site_tool);
  if ((p - reference.p).norm() > runaway)
    return "runaway: the tool is over metrics.runaway_error from its reference";
  return "";
}

}  // namespace

ControllerContext MakeControllerContext(const Scene& scene, const NominalModel& nominal,
                                        const Scenario& s) {
  ControllerContext context;
  context.model = &nominal;
  context.X_BA = scene.X_BA();
  context.torque_limit = scene.TorqueLimits();
  context.q_initial =
      Eigen::Map<const Eigen::VectorXd>(s.robot.initial_q.data(), scene.index().arm_joints());
  context.period = s.control.period;
  context.tool_mass = scene.ToolMass();
  context.p_TS = scene.SensorPositionInTool();
  return context;
}

EpisodeResult RunEpisode(const Scene& scene, const NominalModel& nominal, const Scenario& s,
                         Controller& controller, Timeseries* record, EpisodeObserver* observer,
                         const ReferenceSource* reference_source) {
  const mjModel* m = scene.model();
  const SceneIndex& x = scene.index();
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  mjData* d = data.get();

  // initial state: arm at initial_q, base at rest; the unmodelled joint torques act throughout
  for (int i = 0; i < x.arm_joints(); ++i) {
    d->qpos[x.arm_qpos[i]] = s.robot.initial_q[i];
    d->qfrc_applied[x.arm_dof[i]] = s.robot.joint_torque_disturbance[i];
  }
  mj_forward(m, d);

  controller.Configure(MakeControllerContext(scene, nominal, s));

  WallContact wall(scene, s.wall);
  BaseDriver base(s.base, s.seed);
  PlantIo io(scene, s.sensors, s.seed);
  MeasuredState measured;
  measured.Resize(x.arm_joints());
  io.Measure(d, measured);
  controller.Reset(measured);

  // the task timeline starts from the initial tool pose
  const Eigen::Isometry3d X_IT0 = SitePose(d, x.site_tool);
  const TaskReferenceGenerator timeline(s.task, s.base.motion, X_IT0,
                                        s.wall.face_y - scene.ToolRadius() + s.task.contact_depth);
  const ReferenceSource& task = reference_source ? *reference_source : timeline;
  TaskReference reference;
  task.At(0.0, reference);

  const int control_every = StepsPerControl(s);
  const int record_every =
      static_cast<int>(std::lround(s.output.record_period / s.physics.timestep));
  const long steps = std::lround(s.duration / s.physics.timestep);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(x.arm_joints());

  EpisodeResult result;
  double link_force = 0.0;  // the largest force of the links on the wall since the last row
  const auto start = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) {
    mj_step1(m, d);
    wall.Apply(m, d);
    if (k % control_every == 0) {
      task.At(d->time, reference);
      io.Measure(d, measured);
      controller.Update(measured, reference, tau);
      io.ApplyTorques(tau, d);
      ++result.control_ticks;
    }
    const Eigen::Vector3d base_pose(d->qpos[x.base_qpos[0]], d->qpos[x.base_qpos[1]],
                                    d->qpos[x.base_qpos[2]]);
    io.CommandBase(base.Step(d->time, s.physics.timestep, base_pose), d);
    if (record && k % record_every == 0) {
      record->Record(scene, wall.state(), link_force, reference, d);
      link_force = 0.0;
    }
    if (observer) observer->OnStep(d, reference);
    const double t = d->time;  // MuJoCo resets mjData when it finds a bad acceleration
    mj_step2(m, d);
    link_force = std::max(link_force, LinkWallForce(m, d));
    ++result.physics_steps;
    const std::string reason = Divergence(m, d, scene, reference, s.metrics.runaway_error);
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
