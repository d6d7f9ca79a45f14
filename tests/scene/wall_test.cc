// The wall means what it says: the tool pushed into it with a known constant force settles at
// penetration F/k, and the flange F/T sensor reads that force; sliding, friction is mu f_n; a
// link pushed into it is pushed out, through pairs that find what MuJoCo's broad phase would.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "scene/scene.h"
#include "sim/plant_io.h"
#include "sim/wall_contact.h"
#include "support/twin.h"

namespace mmbench {
namespace {

struct WallCase {
  double stiffness;  // N/m
  double damping;    // N s/m
  double force;      // N
};

class WallTest : public ::testing::TestWithParam<WallCase> {};

TEST_P(WallTest, SettlesAtForceOverStiffnessAndTheSensorReadsTheForce) {
  const WallCase c = GetParam();
  const Scenario s = testing::DefaultScenario({"wall.stiffness=" + std::to_string(c.stiffness),
                                               "wall.damping=" + std::to_string(c.damping)});
  const Scene scene(s);
  // the scene's model with joint friction removed (it would hold part of the load) and the base
  // pinned by stiff springs, so that the only compliance along y is the wall's
  mjModel* m = mj_copyModel(nullptr, scene.model());
  const SceneIndex& x = scene.index();
  for (int i = 0; i < 6; ++i) m->dof_frictionloss[x.arm_dof[i]] = 0.0;
  for (int i = 0; i < 3; ++i) {
    m->jnt_stiffness[m->dof_jntid[x.base_dof[i]]] = 1e7;
    m->dof_damping[x.base_dof[i]] = 1e5;
  }
  testing::DataPtr data = testing::StartState(m, scene, s);
  mjData* d = data.get();
  // move the base (and its spring reference) so that the sphere just touches the face
  const double gap = s.wall.face_y - (d->site_xpos[3 * x.site_tool + 1] + scene.ToolRadius());
  d->qpos[x.base_qpos[1]] = gap;
  m->qpos_spring[x.base_qpos[1]] = gap;
  mj_forward(m, d);

  // torques: the plant's own bias (exact gravity and Coriolis) plus J^T W, where the wrench W
  // pushes along +y with the test's force and holds the other five axes with a stiff PD
  const Eigen::Vector3d p0(d->site_xpos + 3 * x.site_tool);
  const Eigen::Matrix3d R0 = SitePose(d, x.site_tool).linear();
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  WallContact wall(scene, s.wall);
  for (int step = 0; step < 4000; ++step) {
    mj_step1(m, d);
    wall.Apply(m, d);
    mj_jacSite(m, d, jacp.data(), jacr.data(), x.site_tool);
    mjtNum twist[6];
    mj_objectVelocity(m, d, mjOBJ_SITE, x.site_tool, twist, 0);
    const Eigen::Vector3d e_p = p0 - Eigen::Vector3d(d->site_xpos + 3 * x.site_tool);
    const Eigen::AngleAxisd e_r(R0 * SitePose(d, x.site_tool).linear().transpose());
    Eigen::Vector3d force = 2000.0 * e_p - 100.0 * Eigen::Vector3d(twist[3], twist[4], twist[5]);
    force.y() = c.force;
    const Eigen::Vector3d torque =
        50.0 * e_r.angle() * e_r.axis() - 2.0 * Eigen::Vector3d(twist[0], twist[1], twist[2]);
    for (int i = 0; i < 6; ++i) {
      const int dof = x.arm_dof[i];
      double tau = d->qfrc_bias[dof];
      for (int k = 0; k < 3; ++k) {
        tau += jacp[k * m->nv + dof] * force(k) + jacr[k * m->nv + dof] * torque(k);
      }
      d->ctrl[x.arm_actuator[i]] = tau;
    }
    mj_step2(m, d);
  }
  ASSERT_EQ(d->warning[mjWARN_BADQACC].number, 0);

  EXPECT_NEAR(wall.state().penetration, c.force / c.stiffness, 0.02 * c.force / c.stiffness);
  EXPECT_NEAR(wall.state().normal_force, c.force, 0.02 * c.force);

  // sensor: the force of the flange on the tool, in the site frame; the tool pushes the wall
  // with that force less the tool's weight
  const Eigen::Matrix3d R_IS = SitePose(d, x.site_flange).linear();
  const Eigen::Vector3d F_S(d->sensordata + x.flange_force);
  const double tool_mass = m->body_mass[x.body_tool];
  const Eigen::Vector3d on_wall = R_IS * F_S + tool_mass * Eigen::Vector3d(0, 0, -9.81);
  EXPECT_NEAR(on_wall.y(), c.force, 0.02 * c.force);
  EXPECT_NEAR(on_wall.x(), 0.0, 0.02 * c.force);  // no tangential load at rest
  EXPECT_NEAR(on_wall.z(), 0.0, 0.02 * c.force);

  mj_deleteModel(m);
}

INSTANTIATE_TEST_SUITE_P(Stiffness, WallTest,
                         ::testing::Values(WallCase{1e3, 100.0, 10.0}, WallCase{1e5, 1000.0, 10.0},
                                           WallCase{1.8e6, 1470.0, 5.0}),
                         [](const auto& info) {
                           return "k" + std::to_string(static_cast<int>(info.param.stiffness));
                         });

TEST(WallContactTest, SlidingFrictionIsMuTimesTheNormalForce) {
  const Scenario s =
      testing::DefaultScenario({"wall.stiffness=1e4", "wall.damping=0", "wall.friction=0.3"});
  const Scene scene(s);
  const mjModel* m = scene.model();
  const SceneIndex& x = scene.index();
  testing::DataPtr data = testing::StartState(m, scene, s);
  mjData* d = data.get();
  // push the base so the sphere is 2 mm into the wall, sliding along +x at 0.1 m/s
  d->qpos[x.base_qpos[1]] =
      s.wall.face_y - (d->site_xpos[3 * x.site_tool + 1] + scene.ToolRadius()) + 0.002;
  d->qvel[x.base_dof[0]] = 0.1;
  mj_step1(m, d);
  WallContact wall(scene, s.wall);
  const WallContactState& c = wall.Apply(m, d);
  EXPECT_NEAR(c.penetration, 0.002, 1e-12);
  EXPECT_NEAR(c.normal_force, 20.0, 1e-9);
  EXPECT_NEAR(c.friction.x(), -0.3 * 20.0 * 0.1 / std::hypot(0.1, WallContact::kStickSpeed), 1e-9);
  EXPECT_NEAR(c.friction.z(), 0.0, 1e-9);
  // the wrench is applied to the tool body: pushing out of the wall
  EXPECT_NEAR(d->xfrc_applied[6 * x.body_tool + 1], -20.0, 1e-9);
}

TEST(WallContactTest, NoForceApartAndNeverPulling) {
  const Scenario s = testing::DefaultScenario({"wall.damping=1e4"});
  const Scene scene(s);
  const mjModel* m = scene.model();
  const SceneIndex& x = scene.index();
  testing::DataPtr data = testing::StartState(m, scene, s);
  mjData* d = data.get();
  WallContact wall(scene, s.wall);
  mj_step1(m, d);
  EXPECT_EQ(wall.Apply(m, d).normal_force, 0.0);  // 0.34 m off the wall
  // in contact but leaving fast: the damper would pull, the wall does not
  d->qpos[x.base_qpos[1]] =
      s.wall.face_y - (d->site_xpos[3 * x.site_tool + 1] + scene.ToolRadius()) + 0.001;
  d->qvel[x.base_dof[1]] = -1.0;
  mj_step1(m, d);
  EXPECT_EQ(wall.Apply(m, d).normal_force, 0.0);
}

// how far the arm's deepest capsule reaches past the plane y = face_y, and which capsule it is
std::pair<int, double> DeepestLink(const mjModel* m, const mjData* d, double face_y) {
  std::pair<int, double> deepest{-1, -1e9};
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_contype[g] == 0 || m->geom_type[g] != mjGEOM_CAPSULE) continue;
    const double reach = d->geom_xpos[3 * g + 1] +
                         std::abs(d->geom_xmat[9 * g + 5]) * m->geom_size[3 * g + 1] +
                         m->geom_size[3 * g] - face_y;
    if (reach > deepest.second) deepest = {g, reach};
  }
  return deepest;
}

// The links collide with the wall through MuJoCo: a link moved 10 mm into it is in contact at
// that depth and is pushed out, while with contacts off it stays inside.
TEST(LinkWallCollisionTest, ALinkMovedIntoTheWallIsPushedOut) {
  const Scenario s = testing::DefaultScenario();
  const Scene scene(s);
  const SceneIndex& x = scene.index();
  for (const bool collide : {true, false}) {
    mjModel* m = mj_copyModel(nullptr, scene.model());
    if (!collide) m->opt.disableflags |= mjDSBL_CONTACT;
    testing::DataPtr data = testing::StartState(m, scene, s);
    mjData* d = data.get();
    const auto [link, reach] = DeepestLink(m, d, s.wall.face_y);
    ASSERT_GE(link, 0);
    d->qpos[x.base_qpos[1]] -= reach - 0.01;
    mj_forward(m, d);
    ASSERT_NEAR(DeepestLink(m, d, s.wall.face_y).second, 0.01, 1e-9);
    if (collide) {
      ASSERT_EQ(d->ncon, 1);
      const mjContact& c = d->contact[0];
      EXPECT_EQ(std::min(c.geom1, c.geom2), std::min(link, x.geom_wall));
      EXPECT_EQ(std::max(c.geom1, c.geom2), std::max(link, x.geom_wall));
      EXPECT_NEAR(c.dist, -0.01, 1e-9);
    } else {
      EXPECT_EQ(d->ncon, 0);
    }
    // the arm held against gravity, the base's velocity command zero, for 0.3 s
    for (int step = 0; step < 300; ++step) {
      mj_step1(m, d);
      for (int i = 0; i < 6; ++i) d->ctrl[x.arm_actuator[i]] = d->qfrc_bias[x.arm_dof[i]];
      mj_step2(m, d);
    }
    const double after = DeepestLink(m, d, s.wall.face_y).second;
    if (collide) {
      EXPECT_LT(after, 0.002);
    } else {
      EXPECT_GT(after, 0.009);
    }
    mj_deleteModel(m);
  }
}

// The scene checks only its pairs of each link with the wall (collision "predefined"), and they
// find what MuJoCo's broad phase over every geom would (collision "dynamic", by contype and
// conaffinity), contact for contact and in the same order: with the wall's plane through each
// geom that may collide in turn, in the start pose and with the arm swung towards the wall.
TEST(LinkWallCollisionTest, ThePairsFindWhatTheBroadPhaseFinds) {
  const Scenario s = testing::DefaultScenario();
  const Scene scene(s);
  const SceneIndex& x = scene.index();
  mjModel* m = mj_copyModel(nullptr, scene.model());
  ASSERT_EQ(m->opt.collision, mjCOL_PAIR);
  testing::DataPtr data = testing::StartState(m, scene, s);
  mjData* d = data.get();
  const auto contacts = [&](int collision) {
    m->opt.collision = collision;
    mj_forward(m, d);
    std::vector<std::vector<double>> found;
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      found.push_back({double(c.geom1), double(c.geom2), double(c.dim), c.dist, c.includemargin});
      found.back().insert(found.back().end(), c.pos, c.pos + 3);
      found.back().insert(found.back().end(), c.frame, c.frame + 9);
      found.back().insert(found.back().end(), c.friction, c.friction + 5);
      found.back().insert(found.back().end(), c.solref, c.solref + mjNREF);
      found.back().insert(found.back().end(), c.solimp, c.solimp + mjNIMP);
    }
    return found;
  };
  int checked = 0, several = 0;
  for (const double shoulder : {0.0, 0.6}) {
    d->qpos[x.arm_qpos[0]] = s.robot.initial_q[0] + shoulder;
    for (int g = 0; g < m->ngeom; ++g) {
      if (g == x.geom_wall || (!m->geom_contype[g] && !m->geom_conaffinity[g])) continue;
      mj_forward(m, d);
      m->geom_pos[3 * x.geom_wall + 1] = d->geom_xpos[3 * g + 1];
      const auto pairs = contacts(mjCOL_PAIR);
      EXPECT_EQ(pairs, contacts(mjCOL_DYNAMIC)) << mj_id2name(m, mjOBJ_GEOM, g);
      EXPECT_TRUE(std::any_of(pairs.begin(), pairs.end(), [&](const auto& c) {
        return c[0] == g || c[1] == g;
      })) << mj_id2name(m, mjOBJ_GEOM, g);
      ++checked;
      several += pairs.size() > 1;
    }
  }
  EXPECT_EQ(checked, 2 * 7);  // the arm's 7 geoms
  EXPECT_GT(several, 0);      // and planes through several links at once
  mj_deleteModel(m);
}

}  // namespace
}  // namespace mmbench
