// models/ur5e_plant.urdf, the plant's own arm as a nominal model: with the plant's armature its
// every term equals the scene's twin (tests/support/twin.h, copied from the compiled MJCF) at
// random states, and its chain carries the mount body too, as the mount sensor does.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <kdl/rigidbodyinertia.hpp>
#include <random>

#include "model/nominal_model.h"
#include "scene/scene.h"
#include "support/twin.h"

namespace mmbench {
namespace {

TEST(PlantUrdfTest, ItIsTheScenesArmWithItsArmature) {
  const Scenario s = testing::DefaultScenario();
  const Scene scene(s);
  NominalModelOptions options = testing::TwinOptions(scene);
  const NominalModel plant = NominalModel::FromUrdfFile(
      std::string(MMBENCH_SOURCE_DIR) + "/models/ur5e_plant.urdf", options);
  const NominalModel twin = testing::TwinModel(scene);
  NominalDynamics a(plant), b(twin);
  NominalTerms ta, tb;
  ta.Resize(6);
  tb.Resize(6);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q(6), qd(6);
    for (int i = 0; i < 6; ++i) {
      q(i) = u(rng);
      qd(i) = u(rng) / 2.0;
    }
    a.Compute(q, qd, ta);
    b.Compute(q, qd, tb);
    EXPECT_LT((ta.M - tb.M).norm(), 1e-12 * tb.M.norm()) << trial;
    EXPECT_LT((ta.C - tb.C).norm(), 1e-12 * tb.C.norm() + 1e-12) << trial;
    EXPECT_LT((ta.G - tb.G).norm(), 1e-12 * tb.G.norm()) << trial;
    EXPECT_LT((ta.J - tb.J).norm(), 1e-12) << trial;
    EXPECT_LT((ta.Jdot - tb.Jdot).norm(), 1e-12) << trial;
    EXPECT_LT((ta.X_AT.matrix() - tb.X_AT.matrix()).norm(), 1e-12) << trial;
  }
  // the mount body and everything beyond it: MuJoCo's subtree mass of arm_base
  double mass = 0.0;
  for (const KDL::Segment& segment : plant.chain().segments) mass += segment.getInertia().getMass();
  EXPECT_NEAR(mass, scene.model()->body_subtreemass[scene.index().body_arm_base], 1e-12);
}

}  // namespace
}  // namespace mmbench
