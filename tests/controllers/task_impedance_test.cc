// C1-C4 in closed loop with the plant: they hold a pose and track a slow trajectory; the UDE
// removes a constant unknown disturbance while C4 settles where its impedance says; each presses
// a soft wall to its impedance equilibrium; C1's feedforward predicts the paper's base coupling
// (and that coupling overstates the full model's); bad parameters are named (each term of one
// update: task_terms_test.cc; Update's allocations: update_allocation_test.cc).
#include "controllers/task_impedance.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <vector>

#include "config/problems.h"
#include "scenario/load.h"
#include "scene/scene.h"
#include "sim/episode.h"
#include "sim/plant_io.h"
#include "sim/run_scenario.h"
#include "support/plant_terms.h"
#include "support/press.h"
#include "support/twin.h"

namespace mmbench {
namespace {

const std::vector<std::pair<const char*, TaskControllerVariant>> kVariants = {
    {"C1", {true, true, true}},
    {"C2", {true, true, false}},
    {"C3", {true, false, false}},
    {"C4", {false, false, false}}};

// the tool's start pose in {I}
Eigen::Isometry3d StartPose(const Scene& scene, const Scenario& s) {
  const testing::DataPtr d = testing::StartState(scene.model(), scene, s);
  return SitePose(d.get(), scene.index().site_tool);
}

// a slow back-and-forth along a diagonal of the wall's plane (x-z) from the start pose,
// p = p0 + a (1 - cos w t) (1, 0, 1)/sqrt 2, which starts at rest
class Diagonal final : public ReferenceSource {
 public:
  Diagonal(const Eigen::Isometry3d& X0, double amplitude, double period)
      : X0_(X0), a_(amplitude), w_(2.0 * M_PI / period) {}
  void At(double t, TaskReference& out) const override {
    const Eigen::Vector3d u = Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
    out = TaskReference();
    out.R = X0_.linear();
    out.p = X0_.translation() + a_ * (1.0 - std::cos(w_ * t)) * u;
    out.V.head<3>() = a_ * w_ * std::sin(w_ * t) * u;
    out.A.head<3>() = a_ * w_ * w_ * std::cos(w_ * t) * u;
  }

 private:
  Eigen::Isometry3d X0_;
  double a_, w_;
};

// the tool's position error at each physics step from `from` on: RMS and mean
class ErrorLog final : public EpisodeObserver {
 public:
  ErrorLog(const Scene& scene, double from) : scene_(scene), from_(from) {}
  void OnStep(const mjData* d, const TaskReference& ref) override {
    if (d->time < from_) return;
    const Eigen::Vector3d e = Eigen::Vector3d(d->site_xpos + 3 * scene_.index().site_tool) - ref.p;
    sum_ += e;
    sum_sq_ += e.squaredNorm();
    ++n_;
  }
  double Rms() const { return std::sqrt(sum_sq_ / n_); }
  Eigen::Vector3d Mean() const { return sum_ / n_; }

 private:
  const Scene& scene_;
  double from_;
  Eigen::Vector3d sum_ = Eigen::Vector3d::Zero();
  double sum_sq_ = 0.0;
  long n_ = 0;
};

struct Outcome {
  EpisodeResult result;
  double rms = 0.0;            // position error RMS from the observer's start (m)
  Eigen::Vector3d mean_error;  // its mean (m)
  Vector6 s_hat;               // the UDE's estimate at the end
};

Outcome RunClosedLoop(TaskControllerVariant variant, const std::vector<std::string>& overrides,
                      const ReferenceSource* reference, double measure_from,
                      EpisodeObserver* extra = nullptr) {
  const Scenario s = testing::DefaultScenario(overrides);
  const Scene scene(s);
  const NominalModel nominal = MakeNominalModel(s);
  TaskImpedanceController controller(TaskControlOf(s.controller_sections), variant);
  ErrorLog log(scene, measure_from);
  struct Both final : EpisodeObserver {
    EpisodeObserver* a;
    EpisodeObserver* b;
    void OnStep(const mjData* d, const TaskReference& r) override {
      a->OnStep(d, r);
      if (b) b->OnStep(d, r);
    }
  } both;
  both.a = &log;
  both.b = extra;
  Outcome o;
  o.result = RunEpisode(scene, nominal, s, controller, nullptr, &both, reference);
  o.rms = log.Rms();
  o.mean_error = log.Mean();
  o.s_hat = controller.uncertainty_estimate();
  return o;
}

TEST(TaskImpedanceTest, EveryControllerHoldsAPoseAndTracksASlowLine) {
  const Scenario s = testing::DefaultScenario();
  const Scene scene(s);
  const Eigen::Isometry3d X0 = StartPose(scene, s);
  const Diagonal hold(X0, 0.0, 10.0), line(X0, 0.05, 10.0);
  for (const auto& [id, variant] : kVariants) {
    // holding: C4 keeps the offset of the set A / set B gravity mismatch over K_d (about 3 cm);
    // the UDE removes it. Tracking: the joints' 2 N m Coulomb friction sticks at every reversal
    // until the UDE's integral action breaks it free, about 1.5 cm behind the reference
    const double hold_bound = variant.ude ? 0.002 : 0.05;
    const double track_bound = variant.ude ? 0.02 : 0.06;
    const Outcome held = RunClosedLoop(variant, {"duration=8"}, &hold, 4.0);
    ASSERT_TRUE(held.result.status.ok()) << id;
    EXPECT_LT(held.rms, hold_bound) << id;
    const Outcome tracked = RunClosedLoop(variant, {"duration=20"}, &line, 5.0);
    ASSERT_TRUE(tracked.result.status.ok()) << id;
    EXPECT_LT(tracked.rms, track_bound) << id;
  }
}

TEST(TaskImpedanceTest, UdeRemovesAnUnknownTorqueAndC4SettlesAtItsImpedance) {
  const Scenario s = testing::DefaultScenario();
  const Scene scene(s);
  const Eigen::Isometry3d X0 = StartPose(scene, s);
  const Diagonal hold(X0, 0.0, 10.0);
  // joint torques equivalent to 10 N pushing the tool down at the start pose
  const mjModel* m = scene.model();
  testing::DataPtr data = testing::StartState(m, scene, s);
  mjData* d = data.get();
  std::vector<mjtNum> jacp(3 * m->nv);
  mj_jacSite(m, d, jacp.data(), nullptr, scene.index().site_tool);
  const double push = 10.0;
  std::string torques = "robot.joint_torque_disturbance=[";
  for (int i = 0; i < 6; ++i) {
    torques +=
        std::to_string(-push * jacp[2 * m->nv + scene.index().arm_dof[i]]) + (i < 5 ? "," : "]");
  }
  // no joint friction, so that C4's statics are those of its impedance alone; the paper's light
  // damping rings for seconds, so the error is averaged over the last 5 s
  const std::vector<std::string> quiet = {"duration=15", "robot.joint_friction=0"};
  std::vector<std::string> disturbed = quiet;
  disturbed.push_back(torques);
  for (const auto& [id, variant] : kVariants) {
    const Outcome without = RunClosedLoop(variant, quiet, &hold, 10.0);
    const Outcome with = RunClosedLoop(variant, disturbed, &hold, 10.0);
    ASSERT_TRUE(with.result.status.ok()) << id;
    if (variant.ude) {
      EXPECT_LT(with.mean_error.norm(), 0.001) << id;
      // the estimate moves by the disturbance: 10 N along -z, nothing else
      const Vector6 delta = with.s_hat - without.s_hat;
      EXPECT_NEAR(delta(2), -push, 0.05 * push) << id;
      EXPECT_LT(delta.head<2>().norm(), 0.05 * push) << id;
    } else {
      const double K_z = TaskControlOf(s.controller_sections).K_d[2];
      const double sag = with.mean_error.z() - without.mean_error.z();
      EXPECT_NEAR(sag, -push / K_z, 0.1 * push / K_z) << id;
    }
  }
}

TEST(TaskImpedanceTest, EveryControllerPressesTheWallToItsImpedanceEquilibrium) {
  // the reference puts the tool's surface on the wall face and asks for f_d; at rest the
  // impedance u = 0 holds along the normal, K_d e = K_f (f_d - k e), so the wall carries
  // f_d K_f k / (K_d + K_f k). A soft wall and a small K_f put it well below f_d. The plant's
  // exact model (C4 has no UDE to take up an error) and no joint friction (no stiction)
  const double k = 2000.0, K_f = 0.25, f_d = 20.0;
  const Scenario s = testing::DefaultScenario(
      {"duration=14", "robot.joint_friction=0", "wall.stiffness=" + std::to_string(k)});
  const Scene scene(s);
  const NominalModel twin(testing::TwinModel(scene));
  const Eigen::Isometry3d X0 = StartPose(scene, s);
  const Eigen::Vector3d on_wall(X0.translation().x(), s.wall.face_y - scene.ToolRadius(),
                                X0.translation().z());
  ASSERT_GT(on_wall.y() - X0.translation().y(), 0.02) << "the tool starts off the wall";
  const testing::Press press(X0, on_wall, 3.0, f_d, K_f);
  const double K_d = TaskControlOf(s.controller_sections).K_d[1];
  const double expected = f_d * K_f * k / (K_d + K_f * k);
  ASSERT_LT(expected, 0.8 * f_d);  // the equilibrium is not the desired force

  for (const auto& [id, variant] : kVariants) {
    TaskImpedanceController controller(TaskControlOf(s.controller_sections), variant);
    // the wall's normal force on the tool over the last 4 s
    testing::WallForce wall(scene.index().body_tool, 10.0);
    const EpisodeResult result = RunEpisode(scene, twin, s, controller, nullptr, &wall, &press);
    ASSERT_TRUE(result.status.ok()) << id;
    EXPECT_GT(wall.least, 0.0) << id << ": the tool left the wall";
    EXPECT_NEAR(wall.Mean(), expected, 0.02 * expected) << id;
  }
}

TEST(TaskImpedanceTest, TheFixedBaseControllersTrackAReferenceMovingWithTheBaseWithoutBias) {
  // the base drives at a uniform 0.2 m/s from 10 s (reached at 10.1 s) and the timeline's free
  // motion keeps the tool's reference fixed relative to it until the approach at 15 s: relative
  // to the mount the reference stands still. A damping of 20 N s/m against the reference's
  // twist in {I} would hold C3 and C4 D_d v / K_d = 20 mm behind it. The plant's exact model
  // and no friction, so that nothing else offsets them
  const Scenario s = testing::DefaultScenario(
      {"duration=15", "robot.joint_friction=0", "base.motion.forward_speed=0.2",
       "base.motion.start_time=10", "base.motion.random_rms=[0,0,0]", "task.approach_start=15",
       "task.contact_start=20", "task_control.D_d=[20,20,20,1,1,1]"});
  const Scene scene(s);
  const NominalModel twin(testing::TwinModel(scene));
  for (const auto& [id, variant] : kVariants) {
    ErrorLog log(scene, 12.0);
    TaskImpedanceController controller(TaskControlOf(s.controller_sections), variant);
    ASSERT_TRUE(RunEpisode(scene, twin, s, controller, nullptr, &log).status.ok()) << id;
    EXPECT_LT(std::abs(log.Mean().x()), 0.002) << id << ": " << log.Mean().transpose();
  }
}

TEST(TaskImpedanceTest, BandwidthScalesActAsTheScaledFilters) {
  // C1 on a shaking base: scale 2 on G_f2 and 0.5 on G_f1, against those filters written out
  const std::vector<std::string> shaking = {"duration=6", "base.motion.start_time=1",
                                            "base.motion.lateral_amplitude=0.1",
                                            "base.motion.lateral_period=3"};
  std::vector<std::string> scaled = shaking, written = shaking;
  scaled.push_back("task_control.G_f2_bandwidth_scale=2");
  scaled.push_back("task_control.G_f1_bandwidth_scale=0.5");
  const std::string force = "{num: [12], den: [1, 12]}", moment = "{num: [6], den: [1, 6]}";
  const std::string gf1 = "{num: [9], den: [1, 4.2425, 9]}";
  written.push_back("task_control.G_f2=[" + force + "," + force + "," + force + "," + moment + "," +
                    moment + "," + moment + "]");
  written.push_back("task_control.G_f1=[" + gf1 + "," + gf1 + "," + gf1 + "," + gf1 + "," + gf1 +
                    "," + gf1 + "]");
  const Scenario s = testing::DefaultScenario(shaking);
  const Diagonal hold(StartPose(Scene(s), s), 0.0, 10.0);
  const Outcome a = RunClosedLoop(kVariants[0].second, scaled, &hold, 1.0);
  const Outcome b = RunClosedLoop(kVariants[0].second, written, &hold, 1.0);
  const Outcome plain = RunClosedLoop(kVariants[0].second, shaking, &hold, 1.0);
  ASSERT_TRUE(a.result.status.ok());
  EXPECT_LT((a.s_hat - b.s_hat).norm(), 1e-6 * b.s_hat.norm());
  EXPECT_NEAR(a.rms, b.rms, 1e-9);
  EXPECT_GT((a.s_hat - plain.s_hat).norm(), 1e-3 * plain.s_hat.norm());  // and it does act
}

TEST(TaskImpedanceTest, ExtendedUdePredictsTheBaseCoupling) {
  // the base swings sideways (0.1 m, 5 s period) from t = 2 s; the reference stays in {I}
  const std::vector<std::string> shaking = {"duration=17", "base.motion.start_time=2",
                                            "base.motion.lateral_amplitude=0.1",
                                            "base.motion.lateral_period=5"};
  const Scenario s = testing::DefaultScenario(shaking);
  const Scene scene(s);
  const Diagonal hold(StartPose(scene, s), 0.0, 10.0);
  const NominalModel nominal = MakeNominalModel(s);
  TaskImpedanceController c1(TaskControlOf(s.controller_sections), kVariants[0].second);

  // at each control tick: C1's prediction, and mu_c = M0 eta_ddot + C0 eta_dot from the true
  // base motion (no yaw: d = 0)
  struct Coupling final : EpisodeObserver {
    const Scene* scene;
    const TaskImpedanceController* controller;
    std::vector<double> predicted, actual;
    void OnStep(const mjData* d, const TaskReference&) override {
      const long step = std::lround(d->time / 0.001);
      if (d->time < 4.0 || step % 8 != 0) return;
      const SceneIndex& x = scene->index();
      Vector6 eta_dot = Vector6::Zero(), eta_ddot = Vector6::Zero();
      for (int i = 0; i < 2; ++i) {
        eta_dot(i) = d->qvel[x.base_dof[i]];
        eta_ddot(i) = d->qacc[x.base_dof[i]];
      }
      const TaskTerms& terms = controller->terms();
      const Vector6 mu_c = terms.M0 * eta_ddot + terms.C0 * eta_dot;
      predicted.push_back(terms.mu_c_hat(1));
      actual.push_back(mu_c(1));
    }
  } coupling;
  coupling.scene = &scene;
  coupling.controller = &c1;
  ASSERT_TRUE(RunEpisode(scene, nominal, s, c1, nullptr, &coupling, &hold).status.ok());

  const auto mean = [](const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) m += x;
    return m / v.size();
  };
  const double mp = mean(coupling.predicted), ma = mean(coupling.actual);
  double spa = 0.0, spp = 0.0, saa = 0.0;
  for (size_t i = 0; i < coupling.actual.size(); ++i) {
    spa += (coupling.predicted[i] - mp) * (coupling.actual[i] - ma);
    spp += (coupling.predicted[i] - mp) * (coupling.predicted[i] - mp);
    saa += (coupling.actual[i] - ma) * (coupling.actual[i] - ma);
  }
  EXPECT_GT(spa / std::sqrt(spp * saa), 0.9);
  EXPECT_GT(std::sqrt(saa / coupling.actual.size()), 0.5);  // the coupling is not negligible
}

// Why C1 does not beat C2 here (docs/controllers.md): mu_c = M0 (eta_ddot + d_dot) + ... is the
// coupling of the fixed-base equation (dynamics2) rewritten in {I}; the full mobile-manipulator
// dynamics add the arm's own inertial reaction to the base's acceleration, J^-T M_qb eta_ddot
// (M_qb: the arm-base block of the whole robot's mass matrix), which (dynamics2) leaves to f_d.
// On this arm it cancels most of mu_c, so the net coupling is far smaller than C1 predicts.
TEST(TaskImpedanceTest, ThePaperCouplingOverstatesTheFullModelsOne) {
  const Scenario s = testing::DefaultScenario();
  const Scene scene(s);
  const mjModel* m = scene.model();
  const SceneIndex& x = scene.index();
  testing::DataPtr data = testing::StartState(m, scene, s);
  mjData* d = data.get();
  std::vector<mjtNum> full(m->nv * m->nv), jp(3 * m->nv), jr(3 * m->nv);
  mj_fullM(m, full.data(), d->qM);
  mj_jacSite(m, d, jp.data(), jr.data(), x.site_tool);
  Matrix6 J, M_qq;
  Vector6 M_qb_y;  // the arm-base inertia for a lateral (y) base acceleration
  for (int i = 0; i < 6; ++i) {
    const int r = x.arm_dof[i];
    for (int k = 0; k < 3; ++k) {
      J(k, i) = jp[k * m->nv + r];
      J(3 + k, i) = jr[k * m->nv + r];
    }
    for (int j = 0; j < 6; ++j) M_qq(i, j) = full[r * m->nv + x.arm_dof[j]];
    M_qb_y(i) = full[r * m->nv + x.base_dof[1]];
  }
  const Matrix6 J_inv = J.inverse();
  const Vector6 paper = J_inv.transpose() * M_qq * J_inv * Vector6::Unit(1);  // M0 e_y
  const Vector6 full_model = paper - J_inv.transpose() * M_qb_y;
  EXPECT_GT(paper(1), 5.0);                            // kg: the EE's task-space inertia along y
  EXPECT_LT(std::abs(full_model(1)), 0.5 * paper(1));  // the reaction cancels more than half
}

TEST(TaskImpedanceTest, BadParametersAreNamed) {
  const struct {
    const char* yaml;
    const char* key;
    const char* message;
  } cases[] = {
      {"task_control:\n  G_f2:\n    - {num: [6], den: [1, 6]}\n    - {num: [6], den: [1, 6]}\n"
       "    - {num: [6], den: [1, -6]}\n    - {num: [3], den: [1, 3]}\n"
       "    - {num: [3], den: [1, 3]}\n    - {num: [3], den: [1, 3]}\n",
       "task_control.G_f2[2]", "not stable"},
      {"task_control:\n  G_f1:\n    - {num: [1], den: [1, 1]}\n", "task_control.G_f1",
       "must be a list of 6 maps"},
      {"task_control:\n  K_d: [200, 200, -200, 20, 20, 20]\n", "task_control.K_d",
       "[2] must be >= 0"},
      {"task_control:\n  D_d: [2, 2, 2, 1, 1]\n", "task_control.D_d", "must have 6 values"},
      {"task_control:\n  discretization: bilinear\n", "task_control.discretization",
       "allowed: tustin, zoh"},
  };
  for (const auto& c : cases) {
    try {
      LoadScenarioText(c.yaml, "gains.yaml", ".");
      ADD_FAILURE() << "accepted: " << c.yaml;
    } catch (const InputError& e) {
      ASSERT_EQ(e.problems().list().size(), 1u) << e.what();
      const Problem& p = e.problems().list()[0];
      EXPECT_EQ(p.key, c.key) << e.what();
      EXPECT_GT(p.where.line, 0) << e.what();
      EXPECT_NE(p.message.find(c.message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace mmbench
