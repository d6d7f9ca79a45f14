#include "sim/episode.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "scenario/load.h"
#include "sim/base_command.h"
#include "sim/floor_input.h"
#include "sim/plant_io.h"
#include "sim/stop_request.h"
#include "sim/task_reference.h"
#include "sim/time_limit.h"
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

// why the torques of a controller's update cannot drive the arm (its size changed, or an entry
// is not finite; MuJoCo would zero such a control in silence), else ""
std::string TorqueProblem(const Eigen::VectorXd& tau, int joints) {
  if (tau.size() != joints) {
    return "the controller's update resized tau to " + std::to_string(tau.size()) +
           " entries (the arm has " + std::to_string(joints) + " joints)";
  }
  for (int i = 0; i < joints; ++i) {
    if (!std::isfinite(tau(i))) {
      return "the controller's update returned a non-finite torque: tau[" + std::to_string(i) +
             "] = " + std::to_string(tau(i));
    }
  }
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

struct Episode::State {
  State(const Scene& scene, const NominalModel& nominal, const Scenario& s, Controller& controller,
        Timeseries* record, EpisodeObserver* observer, const ReferenceSource* reference_source)
      : scene(scene),
        s(s),
        controller(controller),
        record(record),
        observer(observer),
        data(mj_makeData(scene.model())),
        wall(scene, s.wall),
        floor(scene, s),
        base(s.base, s.seed),
        io(scene, s.sensors, s.seed),
        control_every(StepsPerControl(s)),
        record_every(static_cast<int>(std::lround(s.output.record_period / s.physics.timestep))),
        steps(std::lround(s.duration / s.physics.timestep)),
        tau(Eigen::VectorXd::Zero(scene.index().arm_joints())) {
    const mjModel* m = scene.model();
    const SceneIndex& x = scene.index();
    mjData* d = data.get();

    // initial state: arm at initial_q, base at rest; the unmodelled joint torques act throughout
    for (int i = 0; i < x.arm_joints(); ++i) {
      d->qpos[x.arm_qpos[i]] = s.robot.initial_q[i];
      d->qfrc_applied[x.arm_dof[i]] = s.robot.joint_torque_disturbance[i];
    }
    mj_forward(m, d);

    controller.Configure(MakeControllerContext(scene, nominal, s));
    measured.Resize(x.arm_joints());
    io.Measure(d, measured);
    controller.Reset(measured);

    // the task timeline starts from the initial tool pose
    const Eigen::Isometry3d X_IT0 = SitePose(d, x.site_tool);
    timeline.emplace(s.task, s.base.motion, X_IT0,
                     s.wall.face_y - scene.ToolRadius() + s.task.contact_depth);
    task = reference_source ? reference_source : &*timeline;
    task->At(0.0, reference);
  }

  const Scene& scene;
  const Scenario& s;
  Controller& controller;
  Timeseries* record;
  EpisodeObserver* observer;
  EpisodeDeadline deadline;  // from before the controller is configured
  std::unique_ptr<mjData, DataDeleter> data;
  WallContact wall;
  FloorInput floor;
  BaseDriver base;
  PlantIo io;
  MeasuredState measured;
  std::optional<TaskReferenceGenerator> timeline;
  const ReferenceSource* task = nullptr;
  TaskReference reference;
  const int control_every;
  const int record_every;
  const long steps;
  Eigen::VectorXd tau;
  EpisodeResult result;
  long k = 0;                 // the next physics step
  double link_force = 0.0;    // the largest force of the links on the wall since the last row
  bool step_is_tick = false;  // the step begun is a control tick

  bool Begin();
  void Finish();
};

Episode::Episode(const Scene& scene, const NominalModel& nominal, const Scenario& s,
                 Controller& controller, Timeseries* record, EpisodeObserver* observer,
                 const ReferenceSource* reference)
    : state_(std::make_unique<State>(scene, nominal, s, controller, record, observer, reference)) {}

Episode::~Episode() = default;

bool Episode::done() const {
  return state_->k >= state_->steps || state_->result.status.stopped() || StopRequested();
}
const mjData* Episode::data() const { return state_->data.get(); }
const WallContactState& Episode::wall() const { return state_->wall.state(); }
const TaskReference& Episode::reference() const { return state_->reference; }
const EpisodeResult& Episode::result() const { return state_->result; }

// the first half of step k: positions and velocities, the wall and, at a control tick, the
// reference and the measured state; true at a control tick
bool Episode::State::Begin() {
  mjData* d = data.get();
  step_is_tick = k % control_every == 0;
  mj_step1(scene.model(), d);
  link_force = std::max(link_force, wall.Apply(scene.model(), d).link_force);
  io.Sample(d);
  floor.Apply(d);
  if (step_is_tick) {
    task->At(d->time, reference);
    io.Measure(d, measured);
  }
  return step_is_tick;
}

// the rest of the step begun: at a control tick the torques `tau` applied, then the base, the
// record, the observer, the integration and the divergence checks
void Episode::State::Finish() {
  const mjModel* m = scene.model();
  const SceneIndex& x = scene.index();
  mjData* d = data.get();
  if (step_is_tick) {
    // a controller's torques: the arm's size and finite, or the run fails
    if (tau.size() != x.arm_joints() || !tau.allFinite()) {
      result.status = {"failed", d->time, TorqueProblem(tau, x.arm_joints())};
      ++k;
      return;
    }
    io.ApplyTorques(tau, d);
    ++result.control_ticks;
  }
  const long step = k++;
  const Eigen::Vector3d base_pose(d->qpos[x.base_qpos[0]], d->qpos[x.base_qpos[1]],
                                  d->qpos[x.base_qpos[2]]);
  io.CommandBase(base.Step(d->time, s.physics.timestep, base_pose), d);
  if (record && step % record_every == 0) {
    record->Record(scene, wall.state(), link_force, reference, d);
    link_force = 0.0;
  }
  if (observer) observer->OnStep(d, reference);
  const double t = d->time;  // MuJoCo resets mjData when it finds a bad acceleration
  mj_step2(m, d);
  ++result.physics_steps;
  const std::string reason = Divergence(m, d, scene, reference, s.metrics.runaway_error);
  if (!reason.empty()) result.status = {"diverged", t, reason};
}

bool Episode::Step() {
  if (done()) return false;
  State& e = *state_;
  if (e.Begin()) {
    e.controller.Update(e.measured, e.reference, e.tau);
    // the wall-clock limit, read at every tick (a hung Python controller's update is stopped
    // from outside, python/controller_watchdog.h)
    if (e.deadline.Passed()) {
      const double limit = e.deadline.limit();
      e.result.status = {"failed", e.data->time, TimeLimitReason(limit, e.data->time), limit};
      ++e.k;
      return true;
    }
    if (const char* why = e.controller.Failure()) {
      e.result.status = {"failed", e.data->time, why};
      ++e.k;
      return true;
    }
  }
  e.Finish();
  return true;
}

bool Episode::StepToControl() {
  State& e = *state_;
  while (!done()) {
    if (e.Begin()) return true;
    e.Finish();
  }
  return false;
}

void Episode::Act(const Eigen::VectorXd& tau) {
  state_->tau = tau;
  state_->Finish();
}

const MeasuredState& Episode::measured() const { return state_->measured; }

EpisodeResult RunEpisode(const Scene& scene, const NominalModel& nominal, const Scenario& s,
                         Controller& controller, Timeseries* record, EpisodeObserver* observer,
                         const ReferenceSource* reference_source) {
  Episode episode(scene, nominal, s, controller, record, observer, reference_source);
  const auto start = std::chrono::steady_clock::now();
  while (episode.Step()) {
  }
  EpisodeResult result = episode.result();
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.realtime_factor = result.wall_seconds > 0.0
                               ? result.physics_steps * s.physics.timestep / result.wall_seconds
                               : 0.0;
  return result;
}

}  // namespace mmbench
