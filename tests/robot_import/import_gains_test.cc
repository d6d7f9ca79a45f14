// The task-space gains an import fits to the arm (robot_import/fitted_gains.h): the task inertia
// of the nominal model against the one MuJoCo gives for the same imported arm, the rule against a
// hand-worked case and against a frequency sweep of the impedance it makes, and the UR5e imported
// from its own URDF given the paper's stiffness back (the rule's fixed point).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <string>

#include "robot_import/fitted_gains.h"
#include "robot_import/import.h"
#include "scenario/load.h"
#include "scene/scene.h"
#include "sim/plant_io.h"
#include "support/cli.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;

// the UR5e's own URDF imported into DIR
fs::path ImportUr5e(const testing::TempDir& dir, std::string* output = nullptr) {
  const fs::path out = dir.path() / "ur5e";
  const testing::Outcome r = testing::RunMmbench("import-urdf " + std::string(MMBENCH_SOURCE_DIR) +
                                                 "/models/ur5e_nominal.urdf --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  if (output) *output = r.output;
  return out;
}

// Lambda = (J M^-1 J^T)^-1 at the start from MuJoCo's model of the same arm (the import's
// scene.xml, armature 0.1): the arm's block of mj_fullM, the tool site's Jacobian turned into the
// mount's frame
TEST(TaskInertia, MatchesMujocosModelOfTheImportedArm) {
  const testing::TempDir dir("import_gains_inertia");
  const fs::path out = ImportUr5e(dir);
  const Scenario s = LoadScenario((out / "scenario.yaml").string());
  const Scene scene(s);
  const mjModel* m = scene.model();
  mjData* d = mj_makeData(m);
  const SceneIndex& index = scene.index();
  for (int i = 0; i < 6; ++i) d->qpos[index.arm_qpos[i]] = s.robot.initial_q[i];
  mj_forward(m, d);
  Eigen::MatrixXd full(m->nv, m->nv);
  mj_fullM(m, full.data(), d->qM);  // symmetric: row or column major alike
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jp(3, m->nv), jr(3, m->nv);
  mj_jacSite(m, d, jp.data(), jr.data(), index.site_tool);
  const Eigen::Matrix3d R_AI = (TrueBaseState(scene, d).X_IB * scene.X_BA()).linear().transpose();
  Eigen::MatrixXd M(6, 6), J(6, 6);
  for (int a = 0; a < 6; ++a) {
    for (int b = 0; b < 6; ++b) M(a, b) = full(index.arm_dof[a], index.arm_dof[b]);
    J.block<3, 1>(0, a) = R_AI * jp.col(index.arm_dof[a]);
    J.block<3, 1>(3, a) = R_AI * jr.col(index.arm_dof[a]);
  }
  mj_deleteData(d);
  const Eigen::MatrixXd lambda = (J * M.inverse() * J.transpose()).inverse();
  const std::array<double, 6> mine = TaskInertia(s.robot.nominal_urdf, s.robot.nominal_root_link,
                                                 s.robot.initial_q, kDefaultArmature);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(mine[i], lambda(i, i), 1e-6 * lambda(i, i)) << "axis " << i;
  }
}

// twice the reference's inertia on an axis: twice its stiffness, so the natural frequency
// sqrt(K / Lambda) is the reference's; the damping D = 2 (1/sqrt(2)) sqrt(K Lambda) worked by hand
TEST(FitTaskGains, KeepsTheNaturalFrequencyAndDampsEachAxisAtOneOverRootTwo) {
  const TaskGains g =
      FitTaskGains({200, 200, 200, 20, 20, 20}, {8, 10, 5, 1, 0.1, 0.25}, {16, 5, 5, 3, 0.1, 0.05});
  const std::array<double, 6> K{400, 100, 200, 60, 20, 4}, D{113.1, 31.62, 44.72, 18.97, 2, 0.6325};
  for (int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(g.K_d[i], K[i]) << i;
    EXPECT_DOUBLE_EQ(g.D_d[i], D[i]) << i;
  }
}

// the largest of |K / (K - Lambda w^2 + j D w)| over w up to 20 natural frequencies: how much
// more the impedance gives way to a force at its worst frequency than to a steady one
double CompliancePeak(double K, double D, double lambda) {
  const double wn = std::sqrt(K / lambda);
  double peak = 0.0;
  for (int k = 0; k <= 200000; ++k) {
    const double w = 20.0 * wn * k / 200000;
    peak = std::max(peak, K / std::abs(std::complex<double>(K - lambda * w * w, D * w)));
  }
  return peak;
}

// the fitted impedance, swept over frequency, never gives way more than to a steady force (a
// rounding's 1e-4 aside); the paper's UR5e gains scaled the old way (damping ratio 0.024) peak at
// about 1 / (2 zeta) = 21 times it
TEST(FitTaskGains, TheFittedImpedanceHasNoResonancePeak) {
  const std::array<double, 6> lambda{10.09, 7.981, 5.006, 1.334, 0.1009, 1.069};
  const TaskGains g = FitTaskGains({200, 200, 200, 20, 20, 20},
                                   {8.294, 9.952, 8.701, 1.206, 0.1003, 0.2722}, lambda);
  for (int i = 0; i < 6; ++i) {
    EXPECT_LT(CompliancePeak(g.K_d[i], g.D_d[i], lambda[i]), 1.0 + 1e-4) << i;
    EXPECT_GT(CompliancePeak(g.K_d[i], 0.97 * g.D_d[i], lambda[i]), 1.0 + 1e-4) << i;
  }
  const double K = 115.1, lambda_z = 5.006, D_old = 2.0 * 5.006 / 8.701;  // D_paper r_z
  EXPECT_NEAR(CompliancePeak(K, D_old, lambda_z), 21.0, 1.0);
}

// the UR5e's own URDF imported: its task inertia at the start the paper's UR5e's, and so the
// paper's stiffness back (the rule's fixed point) and the damping at 1/sqrt(2) of critical on
// the UR5e's own task inertia, written into scenario.yaml
TEST(ImportGains, TheUr5eImportedGetsThePapersStiffnessAndItsDampingAtOneOverRootTwo) {
  const testing::TempDir dir("import_gains_ur5e");
  std::string output;
  const fs::path out = ImportUr5e(dir, &output);
  const YAML::Node tc = YAML::LoadFile((out / "scenario.yaml").string())["task_control"];
  const Scenario paper =
      LoadScenario(std::string(MMBENCH_SOURCE_DIR) + "/scenarios/paper/high_dynamic.yaml");
  const std::array<double, 6> lambda =
      TaskInertia(paper.robot.nominal_urdf, paper.robot.nominal_root_link,
                  paper.robot.initial_q, kDefaultArmature);
  const std::array<double, 6> K{200, 200, 200, 20, 20, 20};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(tc["K_d"][i].as<double>(), K[i], 0.02 * K[i]) << i;
    const double D = std::sqrt(2.0 * K[i] * lambda[i]);
    EXPECT_NEAR(tc["D_d"][i].as<double>(), D, 0.02 * D) << i;
  }
  EXPECT_NE(output.find("task-space gains"), std::string::npos) << output;
}

}  // namespace
}  // namespace mmbench
