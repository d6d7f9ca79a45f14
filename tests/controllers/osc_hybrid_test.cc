// osc_hybrid (docs/controllers.md#operational-space-hybrid-forcemotion-control-osc_hybrid): every
// term of one update at a measured state (the base translating and yawing, the arm moving, the
// flange sensor loaded, the reference moving with force axes selected) against the same terms
// formed here from MuJoCo alone (the arm block of mj_fullM, mj_rne, the tool site's Jacobian and
// twist, J_dot by central differences, Lambda as J^-T Mq J^-1); the force integral accumulates,
// is bounded and restarts when an axis leaves force control; in closed loop it presses the
// paper's compliant wall to the desired force, where its integral action must put it.
#include "controllers/osc_hybrid.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "scene/scene.h"
#include "sim/episode.h"
#include "sim/plant_io.h"
#include "sim/run_scenario.h"
#include "support/plant_terms.h"
#include "support/press.h"
#include "support/twin.h"

namespace mmbench {
namespace {

using testing::ExpectClose;
using testing::PlantState;
using testing::Put;

constexpr int kN = 6;  // the UR5e

class OscHybridTest : public ::testing::Test {
 protected:
  OscHybridTest() : s_(testing::DefaultScenario()), scene_(s_), twin_(testing::TwinModel(scene_)) {
    // the base drives and yaws; the arm off its start pose, every joint moving
    x_.base << -0.2, 0.25, -0.4;
    x_.base_rate << -0.25, 0.3, -0.5;
    x_.q = Eigen::Map<const Vector6>(s_.robot.initial_q.data());
    x_.q += Vector6(-0.1, 0.12, -0.15, 0.2, -0.1, 0.3);
    x_.qd << -0.3, 0.4, -0.5, 0.6, -0.4, 0.5;
    mjData* d = mj_makeData(scene_.model());
    Put(scene_, x_, d);
    measured_ = testing::Measured(scene_, x_, d);
    measured_.F_S << -2.0, 4.0, -9.0, 0.2, 0.3, -0.1;
    // the reference off the tool's pose and moving; force control on y and about z
    const Eigen::Isometry3d X_IT = SitePose(d, scene_.index().site_tool);
    ref_.p = X_IT.translation() + Eigen::Vector3d(-0.015, 0.01, 0.02);
    ref_.R = X_IT.linear() * Eigen::AngleAxisd(0.08, Eigen::Vector3d(-1, 2, 1).normalized());
    ref_.V << 0.04, 0.05, -0.03, -0.1, 0.2, 0.1;
    ref_.A << -0.2, 0.3, 0.1, 0.4, -0.5, 0.3;
    ref_.f << 0.0, 8.0, 0.0, 0.0, 0.0, 0.3;
    ref_.K_f << 0.0, 5.0, 0.0, 0.0, 0.0, 0.2;
    mj_deleteData(d);
  }

  // the controller configured on the twin, after `updates` updates at the state
  std::unique_ptr<OscHybridController> Updated(int updates, const TaskReference& ref,
                                               Eigen::VectorXd& tau) const {
    auto c = std::make_unique<OscHybridController>(config_);
    c->Configure(MakeControllerContext(scene_, twin_, s_));
    c->Reset(measured_);
    tau.setZero(kN);
    for (int k = 0; k < updates; ++k) c->Update(measured_, ref, tau);
    return c;
  }

  Scenario s_;
  Scene scene_;
  NominalModel twin_;
  PlantState x_;
  MeasuredState measured_;
  TaskReference ref_;
  OscHybridConfig config_;
};

TEST_F(OscHybridTest, EveryTermIsMuJoCosAtAMovingState) {
  Eigen::VectorXd tau;
  const std::unique_ptr<OscHybridController> c = Updated(1, ref_, tau);
  const OscTerms& a = c->terms<6>();

  const mjModel* m = scene_.model();
  mjData* d = mj_makeData(m);
  Put(scene_, x_, d);
  const SceneIndex& i = scene_.index();
  OscTerms e;
  e.J = testing::WorldJacobian(scene_, d);
  e.J_dot = testing::Derivative(
      scene_, x_, [&](const mjData* at) { return testing::WorldJacobian(scene_, at); });
  e.x_dot = testing::SiteTwist(scene_, d);
  const Matrix6 M = testing::ArmMassMatrix(scene_, d);
  const Vector6 bias = testing::ArmBias(scene_, x_, x_.qd);  // C qd + G
  // the task-space mass of a square J, a second formulation of (J M^-1 J^T)^-1
  const Matrix6 J_inv = e.J.inverse();
  e.Lambda = J_inv.transpose() * M * J_inv;
  ASSERT_GT(Eigen::JacobiSVD<Matrix6>(e.J).singularValues()(5), config_.dls_threshold);

  const Eigen::Isometry3d X_IT = SitePose(d, i.site_tool);
  e.e << X_IT.translation() - ref_.p, testing::Log(X_IT.linear() * ref_.R.transpose());
  e.e_dot = e.x_dot - ref_.V;
  // the tool's wrench on the wall: the flange's on the tool, moved to the tool point, with the
  // tool's weight
  const Eigen::Vector3d r_TS = SitePose(d, i.site_flange).translation() - X_IT.translation();
  const Eigen::Vector3d f_S = X_IT.linear() * measured_.F_S.head<3>();
  const Eigen::Vector3d gravity(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  e.f_c << f_S + scene_.ToolMass() * gravity,
      X_IT.linear() * measured_.F_S.tail<3>() + r_TS.cross(f_S);

  // selection, force PI (one period of the integral), damping, PD
  const Vector6 force = (Vector6() << 0, 1, 0, 0, 0, 1).finished(),
                motion = Vector6::Ones() - force;
  const double T = s_.control.period;
  e.e_f = force.cwiseProduct(ref_.f - e.f_c);
  e.f_integral = config_.contact_wrench_integral_task * T * e.e_f;
  e.f_force =
      force.cwiseProduct(ref_.f + config_.contact_wrench_stiffness_task * e.e_f) + e.f_integral;
  const Vector6 K = Eigen::Map<const Vector6>(config_.motion_stiffness_task.data());
  const Vector6 zeta = Eigen::Map<const Vector6>(config_.motion_damping_ratio_task.data());
  for (int k = 0; k < 6; ++k) {
    e.a(k) =
        motion(k) * (ref_.A(k) - K(k) * e.e(k) - 2.0 * zeta(k) * std::sqrt(K(k)) * e.e_dot(k)) -
        force(k) * config_.contact_damping_task * e.x_dot(k);
  }
  e.f_motion = e.Lambda * (e.a - e.J_dot * x_.qd);
  e.F = e.f_motion + e.f_force;
  Vector6 tau_expected = e.J.transpose() * e.F + bias;
  bool clipped = false;
  for (int k = 0; k < kN; ++k) {
    const mjtNum* range = m->actuator_ctrlrange + 2 * i.arm_actuator[k];
    clipped |= tau_expected(k) < range[0] || tau_expected(k) > range[1];
    tau_expected(k) = std::clamp(tau_expected(k), range[0], range[1]);
  }
  EXPECT_FALSE(clipped) << "the state must stay within the torque limits";
  mj_deleteData(d);

  const double tight = 1e-9, diff = 1e-6;  // exact terms; terms with differences
  ExpectClose(a.J, e.J, tight, "J");
  ExpectClose(a.J_dot, e.J_dot, diff, "J_dot");
  ExpectClose(a.Lambda, e.Lambda, 1e-8, "Lambda");
  ExpectClose(a.x_dot, e.x_dot, tight, "x_dot");
  ExpectClose(a.e, e.e, tight, "e");
  ExpectClose(a.e_dot, e.e_dot, tight, "e_dot");
  EXPECT_EQ(a.force_axes, force);
  ExpectClose(a.f_c, e.f_c, tight, "f_c");
  ExpectClose(a.e_f, e.e_f, tight, "e_f");
  ExpectClose(a.f_integral, e.f_integral, tight, "f_integral");
  ExpectClose(a.f_force, e.f_force, tight, "f_force");
  ExpectClose(a.a, e.a, tight, "a");
  ExpectClose(a.f_motion, e.f_motion, diff, "f_motion");
  ExpectClose(a.F, e.F, diff, "F");
  ExpectClose(Vector6(tau), tau_expected, diff, "tau");
}

TEST_F(OscHybridTest, TheForceIntegralAccumulatesIsBoundedAndRestarts) {
  Eigen::VectorXd tau;
  const Vector6 first = Updated(1, ref_, tau)->terms<6>().f_integral;
  ASSERT_GT(first.cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_EQ(first(0), 0.0);  // a motion axis
  ExpectClose(Updated(5, ref_, tau)->terms<6>().f_integral, Vector6(5.0 * first), 1e-12, "5 ticks");
  // bounded
  config_.contact_integral_limit = 2.0 * first.cwiseAbs().maxCoeff();
  const Vector6 bounded = Updated(5, ref_, tau)->terms<6>().f_integral;
  EXPECT_NEAR(bounded.cwiseAbs().maxCoeff(), config_.contact_integral_limit, 1e-12);
  // y leaves force control on the last of 5 updates: its integral starts again from zero
  OscHybridController c(config_);
  c.Configure(MakeControllerContext(scene_, twin_, s_));
  c.Reset(measured_);
  for (int k = 0; k < 4; ++k) c.Update(measured_, ref_, tau);
  TaskReference free = ref_;
  free.K_f(1) = 0.0;
  c.Update(measured_, free, tau);
  EXPECT_EQ(c.terms<6>().f_integral(1), 0.0);
  EXPECT_EQ(c.terms<6>().force_axes(1), 0.0);
  c.Update(measured_, ref_, tau);
  EXPECT_NEAR(c.terms<6>().f_integral(1), first(1), 1e-12);
}

TEST(OscHybridClosedLoopTest, PressesThePapersWallToTheDesiredForce) {
  // the default timeline to the wall at 20 s and 5 N from then, without the wipe, on the
  // paper's compliant wall, with the joints' friction and the nominal model (set B): the
  // integral action must take the force to f_d itself, whatever the model's errors
  const Scenario s =
      testing::DefaultScenario({"duration=30", "wall.stiffness=1000", "wall.damping=100",
                                "task.force_levels=[5,5,5]", "task.wipe_amplitude=0"});
  const Scene scene(s);
  const NominalModel nominal = MakeNominalModel(s);
  OscHybridController controller(s.controller_sections.Get<OscHybridConfig>(kOscHybridSection));
  testing::WallForce wall(scene.index().body_tool, 26.0);  // the last 4 s
  ASSERT_TRUE(RunEpisode(scene, nominal, s, controller, nullptr, &wall).status.ok());
  EXPECT_GT(wall.least, 0.0) << "the tool left the wall";
  EXPECT_NEAR(wall.Mean(), 5.0, 0.05);
}

}  // namespace
}  // namespace mmbench
