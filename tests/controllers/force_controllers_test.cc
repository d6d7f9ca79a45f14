// Admittance and parallel force/position control (docs/controllers.md): the admittance's
// mass-spring-damper answers a wrench step as its analytic solution does, on a free axis
// critically damped and underdamped and on a force-controlled one, and its F/T filter is the
// exponential smoothing; in closed loop with the plant both press a wall with the desired force
// (each term of one update: task_terms_test.cc; 7 joints: redundant_test.cc).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>

#include "controllers/admittance.h"
#include "controllers/parallel_force_position.h"
#include "scene/scene.h"
#include "sim/episode.h"
#include "sim/plant_io.h"
#include "sim/run_scenario.h"
#include "support/press.h"
#include "support/twin.h"

namespace mmbench {
namespace {

// The admittance at the start pose, standing still, under a constant flange wrench that puts
// the environment's wrench `f_e` (its force; the torque follows from the sensor's offset) on
// the tool; period `T`, the reference in force mode on y asking for `f_d`.
struct Step {
  Step(const AdmittanceConfig& config, double T, const Eigen::Vector3d& f_e, double f_d)
      : s(testing::DefaultScenario()),
        scene(s),
        nominal(MakeNominalModel(s)),
        controller(config, JointPdOf(s.controller_sections)) {
    ControllerContext context = MakeControllerContext(scene, nominal, s);
    context.period = T;
    controller.Configure(context);
    state.Resize(6);
    state.q = context.q_initial;
    // the flange wrench on the tool that the contact f_e balances, with the tool's weight
    NominalDynamics dynamics(nominal);
    NominalTerms terms;
    terms.Resize(6);
    dynamics.Compute(state.q, state.qd, terms);
    const Eigen::Matrix3d R_IT = (context.X_BA * terms.X_AT).linear();
    state.F_S.head<3>() =
        R_IT.transpose() * (-f_e - context.tool_mass * Eigen::Vector3d(0.0, 0.0, -9.81));
    controller.Reset(state);
    reference.p = (context.X_BA * terms.X_AT).translation();
    reference.R = R_IT;
    reference.K_f(1) = 1.0;
    reference.f(1) = f_d;
  }
  const AdmittanceTermsOf<6>& Next() {
    Eigen::VectorXd tau(6);
    controller.Update(state, reference, tau);
    return controller.terms();
  }
  Scenario s;
  Scene scene;
  NominalModel nominal;
  AdmittanceController controller;
  MeasuredState state;
  TaskReference reference;
};

TEST(AdmittanceTest, TheMassSpringDamperAnswersAStepAsItsAnalyticSolution) {
  // x: critically damped; z: damping ratio 0.5; y: force-controlled, a mass and a damper
  // driven by f_e + f_d. Semi-implicit Euler at 1 ms tracks the continuous solution to 1 %
  AdmittanceConfig c;
  c.ft_filter_coefficient = 1.0;  // no filter: the input is the step itself
  c.damping_ratio[2] = 0.5;
  const double T = 0.001, f_d = 10.0;
  const Eigen::Vector3d f_e(3.0, -5.0, 4.0);
  Step step(c, T, f_e, f_d);
  const double M = c.mass[0], K = c.stiffness[0], w = std::sqrt(K / M), D_f = c.force_damping[1];
  const double zeta = 0.5, w_d = w * std::sqrt(1.0 - zeta * zeta);
  double worst[3] = {0.0, 0.0, 0.0};
  for (int k = 1; k <= 3000; ++k) {
    const AdmittanceTermsOf<6>& t = step.Next();
    ASSERT_NEAR(t.F(0), f_e.x(), 1e-9);
    ASSERT_NEAR(t.F(1), f_e.y() + f_d, 1e-9);
    ASSERT_NEAR(t.F(2), f_e.z(), 1e-9);
    const double time = k * T;
    const double x = f_e.x() / K * (1.0 - (1.0 + w * time) * std::exp(-w * time));
    const double z = f_e.z() / K *
                     (1.0 - std::exp(-zeta * w * time) *
                                (std::cos(w_d * time) +
                                 zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(w_d * time)));
    const double F_y = f_e.y() + f_d;
    const double y = F_y / D_f * (time - M / D_f * (1.0 - std::exp(-D_f / M * time)));
    worst[0] = std::max(worst[0], std::abs(t.x(0) - x) / (f_e.x() / K));
    worst[1] = std::max(worst[1], std::abs(t.x(1) - y) / (F_y / D_f * 3.0));
    worst[2] = std::max(worst[2], std::abs(t.x(2) - z) / (f_e.z() / K));
  }
  for (int i = 0; i < 3; ++i) EXPECT_LT(worst[i], 0.01) << "axis " << i;
  // after 3 s the springs hold the static deflections, the force axis drifts at F_y / D_f
  const AdmittanceTermsOf<6>& t = step.Next();
  EXPECT_NEAR(t.x(0), f_e.x() / K, 0.01 * f_e.x() / K);
  EXPECT_NEAR(t.xd(1), (f_e.y() + f_d) / D_f, 1e-3 * (f_e.y() + f_d) / D_f);
}

TEST(AdmittanceTest, TheWrenchFilterIsAnExponentialSmoothing) {
  AdmittanceConfig c;  // a = 0.4
  const Eigen::Vector3d f_e(3.0, -5.0, 4.0);
  Step step(c, 0.008, f_e, 0.0);
  for (int k = 1; k <= 10; ++k) {
    const AdmittanceTermsOf<6>& t = step.Next();
    const double gain = 1.0 - std::pow(1.0 - c.ft_filter_coefficient, k);
    EXPECT_LT((t.w.head<3>() - gain * f_e).norm(), 1e-9) << k;
    EXPECT_LT((t.w - gain * t.f_e).norm(), 1e-9) << k;
  }
}

TEST(AdmittanceTest, AnAxisLeftUnselectedIgnoresTheWrench) {
  AdmittanceConfig c;
  c.selected_axes[0] = 0.0;
  Step step(c, 0.008, Eigen::Vector3d(3.0, -5.0, 4.0), 0.0);
  for (int k = 0; k < 50; ++k) step.Next();
  EXPECT_EQ(step.controller.terms().x(0), 0.0);
  EXPECT_GT(std::abs(step.controller.terms().x(2)), 1e-3);
}

// Both press a soft wall from the start pose: the reference puts the tool's surface on the
// wall's face in 3 s and asks for f_d once there; the force loop's integral action (the
// admittance's force axis has no spring, parallel_fp's force PI an integral) leaves the wall
// carrying f_d exactly, where C4 settles at f_d K_f k / (K_d + K_f k). The plant's exact
// model, no joint friction
TEST(ForceControllersTest, BothPressTheWallWithTheDesiredForce) {
  const double k = 2000.0, f_d = 20.0;
  const Scenario s = testing::DefaultScenario(
      {"duration=14", "robot.joint_friction=0", "wall.stiffness=" + std::to_string(k)});
  const Scene scene(s);
  const NominalModel twin(testing::TwinModel(scene));
  const testing::DataPtr d = testing::StartState(scene.model(), scene, s);
  const Eigen::Isometry3d X0 = SitePose(d.get(), scene.index().site_tool);
  const Eigen::Vector3d on_wall(X0.translation().x(), s.wall.face_y - scene.ToolRadius(),
                                X0.translation().z());
  const testing::Press press(X0, on_wall, 3.0, f_d, 1.0, 3.0);
  std::unique_ptr<Controller> controllers[] = {
      std::make_unique<AdmittanceController>(
          s.controller_sections.Get<AdmittanceConfig>(kAdmittanceSection),
          JointPdOf(s.controller_sections)),
      std::make_unique<ParallelForcePositionController>(
          s.controller_sections.Get<ParallelFpConfig>(kParallelFpSection))};
  const char* ids[] = {"admittance", "parallel_fp"};
  for (int c = 0; c < 2; ++c) {
    testing::WallForce wall(scene.index().body_tool, 10.0);
    const EpisodeResult result =
        RunEpisode(scene, twin, s, *controllers[c], nullptr, &wall, &press);
    ASSERT_TRUE(result.status.ok()) << ids[c];
    EXPECT_GT(wall.least, 0.0) << ids[c] << ": the tool left the wall";
    EXPECT_NEAR(wall.Mean(), f_d, 0.01 * f_d) << ids[c];
  }
}

}  // namespace
}  // namespace mmbench
