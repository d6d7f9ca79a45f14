#include "robot_import/task_layout.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "config/problems.h"
#include "config/yaml_writer.h"
#include "model/nominal_model.h"
#include "scene/scene.h"
#include "robot_import/pose_solver.h"
#include "robot_import/reference_path.h"
#include "sim/base_command.h"
#include "sim/run_scenario.h"

namespace mmbench {
namespace {

// a pose counts as reached within these (m; rad)
constexpr double kPositionTolerance = 1e-4, kOrientationTolerance = 1e-3;
// start configurations tried for the first pose, beside zeros (a fixed draw: the same layout
// every time)
constexpr int kRestarts = 200;
// the task moves towards the arm in these steps until the wall would be nearer the base than
// the scenario allows (wall.face_y >= 0.3 m)
constexpr double kShiftStep = 0.05, kMinFaceY = 0.3;
// start configurations closer than this in every joint are one (rad; m)
constexpr double kSameStart = 1e-3;
// the poses' best layouts followed along the whole reference, sampled every kDensePeriod (s)
constexpr int kDenseCandidates = 8;
constexpr double kDensePeriod = 0.1;

struct Bounds {
  Eigen::VectorXd lower, upper;
  std::vector<bool> turns;  // per joint: revolute (an angle), not prismatic
  bool Hold(const Eigen::VectorXd& q) const {
    return (q.array() >= lower.array()).all() && (q.array() <= upper.array()).all();
  }
  // `q` with each angle turned by whole turns to the one nearest the middle of its limits that
  // lies within them, where one does: the same pose, with the most room to either limit
  Eigen::VectorXd Centred(Eigen::VectorXd q) const {
    for (int i = 0; i < q.size(); ++i) {
      if (!turns[i]) continue;
      const double middle = 0.5 * (lower(i) + upper(i));
      const double turned = q(i) + 2.0 * M_PI * std::round((middle - q(i)) / (2.0 * M_PI));
      if (turned >= lower(i) && turned <= upper(i)) q(i) = turned;
    }
    return q;
  }
};

Bounds JointBounds(const ArmTree& arm) {
  const int n = static_cast<int>(arm.moving_joints.size());
  Bounds b{Eigen::VectorXd::Constant(n, -M_PI), Eigen::VectorXd::Constant(n, M_PI), {}};
  for (int i = 0; i < n; ++i) {
    const urdf::Joint& j = *arm.moving_joints[i];
    b.turns.push_back(j.type != urdf::Joint::PRISMATIC);
    if (j.type != urdf::Joint::CONTINUOUS && j.limits) {
      b.lower(i) = std::max(j.limits->lower, -kInitialQLimit);
      b.upper(i) = std::min(j.limits->upper, kInitialQLimit);
    }
  }
  return b;
}

// The arm's nearest approach to the wall at a configuration (m, negative: into it; at most
// kClearanceHorizon), from MuJoCo's collision of the plant's links with the wall: turned on in a
// copy of the scene (where the wall's law replaces MuJoCo's contacts), every geom but the tool's
// checked, the wall's margin widened so that contacts within the horizon are reported.
class Clearance {
 public:
  explicit Clearance(const Scene& scene)
      : scene_(scene), m_(mj_copyModel(nullptr, scene.model())), d_(mj_makeData(m_)) {
    m_->opt.disableflags &= ~mjDSBL_CONTACT;
    m_->opt.collision = mjCOL_ALL;
    for (int g = 0; g < m_->ngeom; ++g) {
      if (m_->geom_bodyid[g] == scene.index().body_tool) m_->geom_contype[g] = 0;
    }
    m_->geom_margin[scene.index().geom_wall] = kClearanceHorizon;
  }
  ~Clearance() {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }
  Clearance(const Clearance&) = delete;
  Clearance& operator=(const Clearance&) = delete;

  // with the wall's face at `face_y` and the base moved by `base` (x, y, yaw) from its start
  double At(const Eigen::VectorXd& q, double face_y, const Eigen::Vector3d& base) {
    m_->geom_pos[3 * scene_.index().geom_wall + 1] = face_y;
    mj_resetData(m_, d_);
    for (int i = 0; i < q.size(); ++i) d_->qpos[scene_.index().arm_qpos[i]] = q(i);
    for (int k = 0; k < 3; ++k) d_->qpos[scene_.index().base_qpos[k]] += base(k);
    mj_fwdPosition(m_, d_);
    double nearest = kClearanceHorizon;
    for (int i = 0; i < d_->ncon; ++i) {
      const mjContact& c = d_->contact[i];
      const int wall = scene_.index().geom_wall;
      if (c.geom1 == wall || c.geom2 == wall) nearest = std::min(nearest, c.dist);
    }
    return nearest;
  }

 private:
  const Scene& scene_;
  mjModel* m_;
  mjData* d_;
};

// Solves the task's poses within the joint limits: from a seed, and, for an arm of more than six
// joints, at the rest point of its null-space PD towards the start configuration
// (robot_import/pose_solver.h), where the controllers hold it.
class Solver {
 public:
  Solver(const NominalModel& model, Bounds bounds) : pose_(model), bounds_(std::move(bounds)) {}

  // a configuration near `seed` (with stiffness `kp` given, balanced towards `rest`, by default
  // the seed; without, a start, its angles Centred) at which the tool is at `X_AT` within the
  // limits; its distance from a singularity into `sigma`; when there is none, what stopped it
  // into why() (the pose out of reach by so much, or a joint beyond its limit)
  bool Solve(const Eigen::VectorXd& seed, const Eigen::Isometry3d& X_AT, Eigen::VectorXd& q,
             double& sigma, const Eigen::VectorXd* kp = nullptr,
             const Eigen::VectorXd* rest = nullptr) {
    why_.clear();
    double position = 0.0, angle = 0.0;
    q = pose_.Solve(seed, X_AT, position, angle);
    if (!q.allFinite()) {
      why_ = "the solver found no configuration";
      return false;
    }
    if (position > kPositionTolerance || angle > kOrientationTolerance) {
      why_ = "out of reach (the nearest the solver got: " + FormatMilli(position) + " m and " +
             FormatMilli(angle) + " rad off)";
      return false;
    }
    if (kp) q = pose_.Balance(rest ? *rest : seed, *kp, X_AT, q);
    for (int i = 0; i < q.size(); ++i) {
      if (q(i) < bounds_.lower(i) || q(i) > bounds_.upper(i)) {
        why_ = "reached with joint " + std::to_string(i + 1) + " at " + FormatMilli(q(i)) +
               ", beyond its limits [" + FormatMilli(bounds_.lower(i)) + ", " +
               FormatMilli(bounds_.upper(i)) + "]";
        return false;
      }
    }
    if (!kp) q = bounds_.Centred(q);  // a start: the same pose, the most room to its limits
    sigma = SingularityDistance(pose_.J());
    return true;
  }

  // the distance from a singularity at q
  double Singularity(const Eigen::VectorXd& q) {
    pose_.At(q);
    return SingularityDistance(pose_.J());
  }

  // the null-space PD's stiffness at `q0`, up to a common factor
  Eigen::VectorXd Stiffness(const Eigen::VectorXd& q0) { return JointMasses(pose_.Inertia(q0)); }

  const Bounds& bounds() const { return bounds_; }
  const std::string& why() const { return why_; }

 private:
  PoseSolver pose_;
  Bounds bounds_;
  std::string why_;
};

// A tool pose of the task in {I} and the base's planar displacement from its start then (x, y in
// m, yaw in rad).
struct PathPose {
  Eigen::Isometry3d X_IT;
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  std::string name;  // for messages
};

// The start; half way to the wall; at the wall (its face, the contact depth) at the wipe's
// lowest, middle and highest point, each also with the base swayed each way by its amplitude
// and yawed as it is then (the tool's reference stays where it is in {I}; the random changes
// left out).
std::vector<PathPose> PathPoses(const Scenario& s, const Eigen::Isometry3d& X_IT0, double face_y,
                                double tool_radius) {
  // at the sway's extremes (sin = +-1) the yaw's too where their periods are the same (in
  // phase), else either way
  const BaseMotionConfig& m = s.base.motion;
  std::vector<Eigen::Vector3d> corners{Eigen::Vector3d::Zero()};
  for (double sway : {1.0, -1.0}) {
    for (double yaw : m.lateral_period == m.yaw_period ? std::vector<double>{sway}
                                                        : std::vector<double>{1.0, -1.0}) {
      const Eigen::Vector3d corner(0.0, sway * m.lateral_amplitude, yaw * m.yaw_amplitude);
      if (std::find(corners.begin(), corners.end(), corner) == corners.end()) {
        corners.push_back(corner);
      }
    }
  }
  const auto moved = [](const Eigen::Vector3d& base) {
    return base.isZero() ? std::string()
                         : " with the base swayed " + FormatMilli(base.y()) + " m and yawed " +
                               FormatMilli(base.z()) + " rad";
  };
  std::vector<PathPose> poses{{X_IT0, Eigen::Vector3d::Zero(), "the start"}};
  const double y_contact = face_y - tool_radius + s.task.contact_depth;
  Eigen::Isometry3d at = X_IT0;
  at.translation().y() = 0.5 * (X_IT0.translation().y() + y_contact);
  poses.push_back({at, Eigen::Vector3d::Zero(), "half way to the wall"});
  for (double z : {s.task.wipe_center - s.task.wipe_amplitude, s.task.wipe_center,
                   s.task.wipe_center + s.task.wipe_amplitude}) {
    for (const Eigen::Vector3d& base : corners) {
      at.translation() << X_IT0.translation().x(), y_contact, z;
      poses.push_back({at, base, "at the wall at z " + FormatDouble(z) + " m" + moved(base)});
    }
  }
  return poses;
}

}  // namespace

std::optional<TaskLayout> PlaceTask(const ArmTree& arm, const Scenario& task_scenario,
                                    Scenario mine, LayoutFailure& failure) {
  const Placed ur5e = Place(Scene(task_scenario), task_scenario.robot.initial_q);
  const int n = static_cast<int>(arm.moving_joints.size());
  mine.robot.initial_q.assign(n, 0.0);
  const Scene scene(mine);
  const Placed start = Place(scene, mine.robot.initial_q);
  const NominalModel model = MakeNominalModel(mine);
  const double radius = scene.ToolRadius();
  Solver solver(model, JointBounds(arm));
  Clearance clearance(scene);
  // the mount with the base moved by (x, y, yaw) from its start
  const auto mount_of = [&](const Eigen::Vector3d& base) {
    return Eigen::Isometry3d(MovedBase(start.X_IB, base) * scene.X_BA());
  };
  const auto mount_at = [&](const PathPose& pose) { return mount_of(pose.base); };

  std::mt19937_64 rng(1);
  std::vector<Eigen::VectorXd> seeds{Eigen::VectorXd::Zero(n)};
  for (int k = 0; k < kRestarts; ++k) {
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) {
      q(i) = std::uniform_real_distribution<double>(solver.bounds().lower(i),
                                                    solver.bounds().upper(i))(rng);
    }
    seeds.push_back(q);
  }

  std::string reached_start;  // what the best failure reached, for the message
  std::string best_failure;   // the farthest any start configuration got, and what stopped it
  double best_failure_shift = 0.0;
  int best_reached = 0;
  for (int step = 0; task_scenario.wall.face_y - step * kShiftStep >= kMinFaceY - 1e-12; ++step) {
    const double shift = step * kShiftStep;
    Eigen::Isometry3d X_IT0 = ur5e.X_IT;
    X_IT0.translation().y() -= shift;
    const double face_y = std::round((task_scenario.wall.face_y - shift) * 1e9) / 1e9;
    const std::vector<PathPose> poses = PathPoses(task_scenario, X_IT0, face_y, radius);
    // the layouts of whole paths, distinct
    std::vector<TaskLayout> whole;
    int most_reached = 0;
    std::string first_why;  // why the start pose failed, from zeros
    for (const Eigen::VectorXd& seed : seeds) {
      Eigen::VectorXd q0, q;
      TaskLayout candidate;
      double sigma = 0.0;
      if (!solver.Solve(seed, mount_at(poses[0]).inverse() * poses[0].X_IT, q0, sigma)) {
        if (first_why.empty()) first_why = solver.why();
        continue;
      }
      candidate.min_singular = sigma;
      candidate.clearance = clearance.At(q0, face_y, poses[0].base);
      const Eigen::VectorXd kp = solver.Stiffness(q0);
      int reached = 1;
      // every other pose from the start configuration: the arm's own branch, and a redundant
      // arm's self-motion where its null-space PD holds it
      for (size_t p = 1; p < poses.size(); ++p, ++reached) {
        if (!solver.Solve(q0, mount_at(poses[p]).inverse() * poses[p].X_IT, q, sigma, &kp)) break;
        candidate.min_singular = std::min(candidate.min_singular, sigma);
        candidate.clearance = std::min(candidate.clearance, clearance.At(q, face_y, poses[p].base));
      }
      if (reached > best_reached && reached < static_cast<int>(poses.size())) {
        best_reached = reached;
        best_failure = "the best start configuration reaches " + std::to_string(reached - 1) +
                       " of the " + std::to_string(poses.size() - 1) + " wiping poses; the next, " +
                       poses[reached].name + ", is " + solver.why();
        best_failure_shift = shift;
      }
      most_reached = std::max(most_reached, reached);
      const bool known = std::any_of(whole.begin(), whole.end(), [&](const TaskLayout& l) {
        return (Eigen::Map<const Eigen::VectorXd>(l.initial_q.data(), n) - q0)
                   .cwiseAbs()
                   .maxCoeff() < kSameStart;
      });
      if (reached == static_cast<int>(poses.size()) && !known) {
        candidate.initial_q.assign(q0.data(), q0.data() + n);
        whole.push_back(candidate);
      }
    }
    // the best of the poses' kDenseCandidates best, each along its whole reference: clear of the
    // wall by kLayoutClearance where any is, then the farthest from a singularity
    std::stable_sort(whole.begin(), whole.end(), BetterLayout);
    whole.resize(std::min<size_t>(whole.size(), kDenseCandidates));
    std::optional<TaskLayout> best;
    const double excursion = kExcursionSigmas * RandomExcursionRms(task_scenario.base.motion).y();
    for (TaskLayout& l : whole) {
      const Eigen::VectorXd q0 = Eigen::Map<const Eigen::VectorXd>(l.initial_q.data(), n);
      const Eigen::VectorXd kp = solver.Stiffness(q0);
      Scenario laid = mine;
      laid.robot.initial_q = l.initial_q;
      laid.wall.face_y = face_y;
      const ReferencePath path = SolveReferencePath(laid, scene, model, kDensePeriod);
      if (path.left_reach_at >= 0.0 ||
          !std::all_of(path.q.begin(), path.q.end(),
                       [&](const Eigen::VectorXd& q) { return solver.bounds().Hold(q); })) {
        continue;  // the reference leaves the reach or the joint limits
      }
      for (size_t k = 0; k < path.q.size(); ++k) {
        l.min_singular = std::min(l.min_singular, solver.Singularity(path.q[k]));
        l.clearance = std::min(l.clearance, clearance.At(path.q[k], face_y, path.base[k]));
        // the base farther each way along y by the random changes' excursion, the tool where it
        // is: the links' clearance there, where the arm reaches it
        if (excursion == 0.0) continue;
        const Eigen::Isometry3d X_IT = mount_of(path.base[k]) * path.X_AT[k];
        for (double dy : {excursion, -excursion}) {
          const Eigen::Vector3d moved = path.base[k] + Eigen::Vector3d(0.0, dy, 0.0);
          Eigen::VectorXd q;
          double sigma = 0.0;
          if (solver.Solve(path.q[k], mount_of(moved).inverse() * X_IT, q, sigma, &kp, &q0)) {
            l.clearance = std::min(l.clearance, clearance.At(q, face_y, moved));
          }
        }
      }
      if (!best || BetterLayout(l, *best)) best = l;
    }
    if (best) {
      best->face_y = face_y;
      best->shift = shift;
      best->path_points = static_cast<int>(poses.size());
      return best;
    }
    if (most_reached == 0 && best_failure.empty()) {
      best_failure = "the start pose is " + first_why + " (from zeros)";
      best_failure_shift = shift;
    }
    if (shift == 0.0) {
      reached_start = most_reached == 0 ? "it cannot put the tool at the start pose"
                                        : "it reaches " + std::to_string(most_reached - 1) +
                                              " of the " + std::to_string(poses.size() - 1) +
                                              " wiping poses from the start pose";
    }
  }
  failure = {best_reached, best_failure_shift, best_failure, reached_start};
  return std::nullopt;
}

bool BetterLayout(const TaskLayout& a, const TaskLayout& b) {
  const bool a_clear = a.clearance >= kLayoutClearance, b_clear = b.clearance >= kLayoutClearance;
  if (a_clear != b_clear) return a_clear;
  return a_clear ? a.min_singular > b.min_singular : a.clearance > b.clearance;
}

std::string LayoutRefusal(const Scenario& task_scenario, const std::string& from_start,
                          const std::string& searched, const LayoutFailure& best,
                          const std::string& best_at) {
  const Eigen::Isometry3d X_IT = Place(Scene(task_scenario), task_scenario.robot.initial_q).X_IT;
  return "the arm cannot do the wiping task within its joint limits: with the UR5e scenarios' "
         "layout (the tool " +
         FormatMilli(task_scenario.wall.face_y - X_IT.translation().y()) +
         " m from the wall, the wipe at z " +
         FormatMilli(task_scenario.task.wipe_center - task_scenario.task.wipe_amplitude) + " to " +
         FormatMilli(task_scenario.task.wipe_center + task_scenario.task.wipe_amplitude) + " m) " +
         from_start + ", nor with the wall and the start moved up to " +
         FormatMilli(task_scenario.wall.face_y - kMinFaceY) + " m towards it" + searched +
         ". Best found, " + best_at + "with the task moved " + FormatMilli(best.shift) +
         " m: " + best.best + " (docs/robot_import.md#the-task)";
}

}  // namespace mmbench
