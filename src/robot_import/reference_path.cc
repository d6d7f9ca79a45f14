#include "robot_import/reference_path.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "robot_import/pose_solver.h"
#include "sim/base_command.h"
#include "sim/plant_io.h"
#include "sim/task_reference.h"

namespace mmbench {
namespace {

// a sample counts as reached within this (m)
constexpr double kReachTolerance = 1e-3;

}  // namespace

Placed Place(const Scene& scene, const std::vector<double>& q) {
  mjData* d = mj_makeData(scene.model());
  for (int i = 0; i < scene.index().arm_joints(); ++i) d->qpos[scene.index().arm_qpos[i]] = q[i];
  mj_forward(scene.model(), d);
  const Placed p{SitePose(d, scene.index().site_tool), TrueBaseState(scene, d).X_IB};
  mj_deleteData(d);
  return p;
}

ReferencePath SolveReferencePath(const Scenario& s, const Scene& scene, const NominalModel& model,
                                 double period) {
  const int n = scene.index().arm_joints();
  const auto [X_IT0, X_IB0] = Place(scene, s.robot.initial_q);
  const TaskReferenceGenerator reference(s.task, s.base.motion, X_IT0,
                                         s.wall.face_y - scene.ToolRadius() + s.task.contact_depth);
  const BaseMotionConfig& m = s.base.motion;
  PoseSolver pose(model);
  const Eigen::VectorXd q0 = Eigen::Map<const Eigen::VectorXd>(s.robot.initial_q.data(), n);
  const Eigen::VectorXd kp = JointMasses(pose.Inertia(q0));

  ReferencePath path;
  path.period = period;
  Eigen::VectorXd previous = q0;
  TaskReference ref;
  const int samples = static_cast<int>(s.duration / period) + 1;
  for (int k = 0; k < samples; ++k) {
    const double t = k * period;
    reference.At(t, ref);
    const double tau = std::max(0.0, t - m.start_time);
    const Eigen::Vector3d planar(
        ForwardDrive(m, t).x, m.lateral_amplitude * std::sin(2 * M_PI * tau / m.lateral_period),
        m.yaw_amplitude * std::sin(2 * M_PI * tau / m.yaw_period));
    const Eigen::Isometry3d X_IA = MovedBase(X_IB0, planar) * scene.X_BA();
    Eigen::Isometry3d X_IT = Eigen::Isometry3d::Identity();
    X_IT.linear() = ref.R;
    X_IT.translation() = ref.p;
    const Eigen::Isometry3d X_AT = X_IA.inverse() * X_IT;
    double position = 0.0, angle = 0.0;
    Eigen::VectorXd q = pose.Solve(previous, X_AT, position, angle);
    if (!q.allFinite() || position > kReachTolerance) {
      path.left_reach_at = t;
      break;
    }
    q = pose.Balance(q0, kp, X_AT, q);
    previous = q;
    path.q.push_back(q);
    path.base.push_back(planar);
    path.force_A.push_back(X_IA.linear().transpose() * ref.f.head<3>());
    path.X_AT.push_back(X_AT);
  }
  return path;
}

}  // namespace mmbench
