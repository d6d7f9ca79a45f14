// Eq. (kine7), x_dot = eta_dot + J_hat q_dot + d, against MuJoCo's measured tool-site velocity
// while the base translates and yaws and the arm moves.
#include "model/coupling.h"

#include <gtest/gtest.h>

#include <random>

#include "scene/scene.h"
#include "sim/plant_io.h"
#include "support/twin.h"

namespace mmbench {
namespace {

TEST(CouplingTest, ToolTwistEqualsMujocoWhileTheBaseMoves) {
  const Scenario scenario = testing::DefaultScenario();
  const Scene scene(scenario);
  const mjModel* m = scene.model();
  const SceneIndex& x = scene.index();
  mjData* d = mj_makeData(m);
  const NominalModel nominal = NominalModel::FromUrdfFile(scenario.robot.nominal_urdf, {});
  NominalDynamics dynamics(nominal);
  NominalTerms terms;
  terms.Resize(nominal.dof());
  CouplingTerms coupling;
  coupling.Resize(nominal.dof());

  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    mj_resetData(m, d);
    for (int i = 0; i < 3; ++i) {
      d->qpos[x.base_qpos[i]] = u(rng);
      d->qvel[x.base_dof[i]] = u(rng);
    }
    Eigen::VectorXd q(6), qd(6);
    for (int i = 0; i < 6; ++i) {
      q(i) = d->qpos[x.arm_qpos[i]] = 2.0 * u(rng);
      qd(i) = d->qvel[x.arm_dof[i]] = u(rng);
    }
    mj_forward(m, d);

    dynamics.Compute(q, qd, terms);
    ComputeCoupling(scene.X_BA(), TrueBaseState(scene, d), terms, qd, coupling);

    mjtNum twist[6];  // [angular; linear] at the site, world axes
    mj_objectVelocity(m, d, mjOBJ_SITE, x.site_tool, twist, 0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(coupling.x_dot(k), twist[3 + k], 1e-8) << "v" << k << " trial " << trial;
      EXPECT_NEAR(coupling.x_dot(3 + k), twist[k], 1e-8) << "w" << k << " trial " << trial;
    }
    // the base's own contribution is real: without eta_dot and d the prediction is off
    const Vector6 arm_only = coupling.J_hat * qd;
    EXPECT_GT((coupling.x_dot - arm_only).norm(), 1e-3);
  }
  mj_deleteData(d);
}

}  // namespace
}  // namespace mmbench
