// The wiping task's reference as the arm follows it (robot_import/reference_path.h), checked by
// MuJoCo's own kinematics: at every sample, the plant with its arm at the solved configuration
// and its base at the commanded planar pose puts the tool where the task's reference wants it.
#include "robot_import/reference_path.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "scenario/load.h"
#include "sim/plant_io.h"
#include "sim/run_scenario.h"
#include "sim/task_reference.h"

namespace mmbench {
namespace {

TEST(ReferencePathTest, TheSolvedPathPutsTheToolOnTheReferenceInMujoco) {
  const Scenario s =
      LoadScenario(std::string(MMBENCH_SOURCE_DIR) + "/scenarios/paper/high_dynamic.yaml");
  const Scene scene(s);
  const ReferencePath path = SolveReferencePath(s, scene, MakeNominalModel(s), 0.1);
  EXPECT_LT(path.left_reach_at, 0.0);
  ASSERT_EQ(path.q.size(), 651u);

  mjData* d = mj_makeData(scene.model());
  const SceneIndex& index = scene.index();
  for (int i = 0; i < index.arm_joints(); ++i) d->qpos[index.arm_qpos[i]] = s.robot.initial_q[i];
  mj_forward(scene.model(), d);
  const TaskReferenceGenerator reference(s.task, s.base.motion, SitePose(d, index.site_tool),
                                         s.wall.face_y - scene.ToolRadius() + s.task.contact_depth);
  double sway = 0.0;  // the largest sway met, so that the base did move
  TaskReference ref;
  for (size_t k = 0; k < path.q.size(); ++k) {
    mj_resetData(scene.model(), d);
    for (int i = 0; i < index.arm_joints(); ++i) d->qpos[index.arm_qpos[i]] = path.q[k](i);
    for (int a = 0; a < 3; ++a) d->qpos[index.base_qpos[a]] += path.base[k](a);
    mj_forward(scene.model(), d);
    reference.At(k * path.period, ref);
    const Eigen::Isometry3d X_IT = SitePose(d, index.site_tool);
    EXPECT_LT((X_IT.translation() - ref.p).norm(), 1e-6) << k;
    EXPECT_LT(Eigen::AngleAxisd(X_IT.linear() * ref.R.transpose()).angle(), 1e-6) << k;
    sway = std::max(sway, std::abs(path.base[k](1)));
  }
  EXPECT_NEAR(sway, s.base.motion.lateral_amplitude, 1e-3);
  mj_deleteData(d);
}

}  // namespace
}  // namespace mmbench
