// The wall's contact law (src/sim/wall_contact.h), evaluated at one instant and checked against
// the formula computed here: normal force max(0, k x + b x_dot), friction
// -mu f_n v_t / sqrt(|v_t|^2 + v_s^2) with v_t the slip of the sphere's deepest point in the wall
// plane, both applied at that point and written as the tool body's wrench about its centre of
// mass. The tool's velocity comes from MuJoCo's site Jacobian, not from the code under test.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "sim/wall_contact.h"
#include "support/twin.h"

namespace mmbench {
namespace {

constexpr double kStiffness = 2e4;  // N/m
constexpr double kDamping = 3000;   // N s/m
constexpr double kFriction = 0.4;   // -

struct Motion {
  double penetration;       // m
  double dq_arm[6];         // arm joint offsets from initial_q (rad)
  double base_velocity[3];  // v_x, v_y (m/s), yaw rate (rad/s)
  double arm_rates[6];      // rad/s
};

struct Expected {
  double penetration, rate, normal_force;
  Eigen::Vector3d slip, friction, force, torque;
};

class WallLaw {
 public:
  WallLaw()
      : scenario_(testing::DefaultScenario({"wall.stiffness=" + std::to_string(kStiffness),
                                            "wall.damping=" + std::to_string(kDamping),
                                            "wall.friction=" + std::to_string(kFriction)})),
        scene_(scenario_),
        data_(testing::StartState(scene_.model(), scene_, scenario_)),
        wall_(scene_, scenario_.wall) {}

  // Puts the robot in `motion` (the base shifted along y for the penetration), applies the
  // contact and returns what the law says, computed independently.
  Expected Set(const Motion& motion) {
    const mjModel* m = scene_.model();
    const SceneIndex& x = scene_.index();
    mjData* d = data_.get();
    mj_resetData(m, d);
    for (int i = 0; i < 6; ++i) {
      d->qpos[x.arm_qpos[i]] = scenario_.robot.initial_q[i] + motion.dq_arm[i];
      d->qvel[x.arm_dof[i]] = motion.arm_rates[i];
    }
    mj_forward(m, d);
    const double radius = scene_.ToolRadius();
    d->qpos[x.base_qpos[1]] =
        scenario_.wall.face_y + motion.penetration - (d->site_xpos[3 * x.site_tool + 1] + radius);
    for (int i = 0; i < 3; ++i) d->qvel[x.base_dof[i]] = motion.base_velocity[i];
    mj_step1(m, d);

    std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
    mj_jacSite(m, d, jacp.data(), jacr.data(), x.site_tool);
    Eigen::Vector3d v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < m->nv; ++j) {
        v(k) += jacp[k * m->nv + j] * d->qvel[j];
        w(k) += jacr[k * m->nv + j] * d->qvel[j];
      }
    }
    const Eigen::Vector3d center(d->site_xpos + 3 * x.site_tool);
    const Eigen::Vector3d arm = radius * Eigen::Vector3d::UnitY();  // to the deepest point

    Expected e;
    e.penetration = center.y() + radius - scenario_.wall.face_y;
    e.rate = v.y();
    e.normal_force =
        e.penetration > 0.0 ? std::max(0.0, kStiffness * e.penetration + kDamping * e.rate) : 0.0;
    e.slip = v + w.cross(arm);
    e.slip.y() = 0.0;
    const double vs = WallContact::kStickSpeed;
    e.friction = -kFriction * e.normal_force * e.slip / std::sqrt(e.slip.squaredNorm() + vs * vs);
    e.force = e.friction - e.normal_force * Eigen::Vector3d::UnitY();
    e.torque = (center + arm - Eigen::Vector3d(d->xipos + 3 * x.body_tool)).cross(e.force);
    wall_.Apply(m, d);
    return e;
  }

  const WallContactState& state() const { return wall_.state(); }
  Eigen::Vector3d AppliedForce() const { return Applied(0); }
  Eigen::Vector3d AppliedTorque() const { return Applied(3); }

 private:
  Eigen::Vector3d Applied(int offset) const {
    return Eigen::Vector3d(data_->xfrc_applied + 6 * scene_.index().body_tool + offset);
  }

  Scenario scenario_;
  Scene scene_;
  testing::DataPtr data_;
  WallContact wall_;
};

void ExpectLaw(const WallLaw& law, const Expected& e, double scale) {
  const double tol = 1e-9 * scale;
  EXPECT_NEAR(law.state().penetration, e.penetration, 1e-12);
  EXPECT_NEAR(law.state().penetration_rate, e.rate, 1e-12);
  EXPECT_NEAR(law.state().normal_force, e.normal_force, tol);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(law.state().friction(k), e.friction(k), tol) << "friction " << k;
    EXPECT_NEAR(law.AppliedForce()(k), e.force(k), tol) << "force " << k;
    EXPECT_NEAR(law.AppliedTorque()(k), e.torque(k), tol) << "torque " << k;
  }
}

TEST(WallLawTest, BaseSlidingIntoTheWallWithNumbersChosenHere) {
  // arm still, base at v = (0.03, 0.01) m/s: x = 3 mm, x_dot = 0.01 m/s,
  // f_n = 2e4 * 0.003 + 3000 * 0.01 = 90 N, slip (0.03, 0, 0) m/s
  WallLaw law;
  law.Set({0.003, {}, {0.03, 0.01, 0.0}, {}});
  const double fn = 90.0;
  const double fx = -kFriction * fn * 0.03 / std::hypot(0.03, WallContact::kStickSpeed);
  EXPECT_NEAR(law.state().penetration, 0.003, 1e-12);
  EXPECT_NEAR(law.state().penetration_rate, 0.01, 1e-12);
  EXPECT_NEAR(law.state().normal_force, fn, 1e-9);
  EXPECT_NEAR(law.AppliedForce().x(), fx, 1e-9);
  EXPECT_NEAR(law.AppliedForce().y(), -fn, 1e-9);
  EXPECT_NEAR(law.AppliedForce().z(), 0.0, 1e-9);
}

TEST(WallLawTest, RotatedToolSlippingInTwoDirectionsWhilePressingIn) {
  // wrists turned so that the tool is not square to the wall; the shoulder and wrists move, so
  // the sphere's centre slides along x and z and its spin adds to the slip at the contact
  WallLaw law;
  const Expected e = law.Set({0.002,
                              {0.0, 0.1, -0.2, 0.4, 0.5, 0.3},
                              {0.02, 0.005, 0.1},
                              {0.3, -0.2, 0.2, 0.5, -0.8, 1.5}});
  // the case is what it claims: a real rate term, slip in both directions of the plane, and a
  // spin that changes the slip
  ASSERT_GT(std::abs(kDamping * e.rate), 0.2 * kStiffness * e.penetration);
  ASSERT_GT(std::abs(e.slip.x()), 0.02);
  ASSERT_GT(std::abs(e.slip.z()), 0.02);
  ExpectLaw(law, e, e.normal_force);
  EXPECT_GT(law.AppliedTorque().norm(), 0.01 * e.normal_force);
}

TEST(WallLawTest, SlipBelowTheStickSpeedIsViscous) {
  // slip of 1 mm/s, a fifth of v_s: friction well below mu f_n, in proportion to the slip
  WallLaw law;
  const Expected e = law.Set({0.004, {}, {0.001, 0.0, 0.0}, {}});
  ExpectLaw(law, e, e.normal_force);
  EXPECT_LT(std::abs(law.state().friction.x()), 0.25 * kFriction * e.normal_force);
}

TEST(WallLawTest, LeavingTheWallTheDamperSubtractsButNeverPulls) {
  WallLaw law;
  // leaving slowly: k x = 60 N, b x_dot = -30 N, f_n = 30 N
  law.Set({0.003, {}, {0.02, -0.01, 0.0}, {}});
  EXPECT_NEAR(law.state().normal_force, 30.0, 1e-9);
  EXPECT_NEAR(law.AppliedForce().y(), -30.0, 1e-9);
  // leaving fast: k x + b x_dot = 60 - 1500 N < 0, no force of any kind
  law.Set({0.003, {}, {0.02, -0.5, 0.0}, {}});
  EXPECT_EQ(law.state().normal_force, 0.0);
  EXPECT_EQ(law.state().friction.norm(), 0.0);
  EXPECT_EQ(law.AppliedForce().norm(), 0.0);
  EXPECT_EQ(law.AppliedTorque().norm(), 0.0);
  // apart, moving in: nothing either
  const Expected e = law.Set({-0.001, {}, {0.02, 0.5, 0.0}, {}});
  EXPECT_LT(e.penetration, 0.0);
  EXPECT_EQ(law.state().normal_force, 0.0);
  EXPECT_EQ(law.AppliedForce().norm(), 0.0);
}

}  // namespace
}  // namespace mmbench
