#include "support/plant_terms.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/plant_io.h"

namespace mmbench::testing {

constexpr int kN = 6;  // the UR5e

void RandomArmState(const Scene& scene, mjData* d, std::mt19937_64& rng, Eigen::VectorXd& q,
                    Eigen::VectorXd& qd) {
  std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-2.0, 2.0), pos(-1.0, 1.0);
  q.resize(kN);
  qd.resize(kN);
  const SceneIndex& x = scene.index();
  mj_resetData(scene.model(), d);
  for (int i = 0; i < 3; ++i) d->qpos[x.base_qpos[i]] = pos(rng);
  for (int i = 0; i < kN; ++i) {
    q(i) = d->qpos[x.arm_qpos[i]] = angle(rng);
    qd(i) = d->qvel[x.arm_dof[i]] = rate(rng);
  }
  mj_forward(scene.model(), d);
}

Eigen::MatrixXd ArmMassMatrix(const Scene& scene, const mjData* d) {
  const mjModel* m = scene.model();
  std::vector<mjtNum> full(m->nv * m->nv);
  mj_fullM(m, full.data(), d->qM);
  Eigen::MatrixXd M(kN, kN);
  for (int i = 0; i < kN; ++i) {
    for (int j = 0; j < kN; ++j) {
      M(i, j) = full[scene.index().arm_dof[i] * m->nv + scene.index().arm_dof[j]];
    }
  }
  return M;
}

Eigen::MatrixXd ToolJacobianInA(const Scene& scene, const mjData* d) {
  const mjModel* m = scene.model();
  std::vector<mjtNum> jp(3 * m->nv), jr(3 * m->nv);
  mj_jacSite(m, d, jp.data(), jr.data(), scene.index().site_tool);
  const Eigen::Matrix3d R_IA = (TrueBaseState(scene, d).X_IB * scene.X_BA()).linear();
  Eigen::MatrixXd J(6, kN);
  for (int i = 0; i < kN; ++i) {
    const int c = scene.index().arm_dof[i];
    J.block<3, 1>(0, i) =
        R_IA.transpose() * Eigen::Vector3d(jp[c], jp[m->nv + c], jp[2 * m->nv + c]);
    J.block<3, 1>(3, i) =
        R_IA.transpose() * Eigen::Vector3d(jr[c], jr[m->nv + c], jr[2 * m->nv + c]);
  }
  return J;
}

Matrix6 BlockDiagonal(const Eigen::Matrix3d& R) {
  Matrix6 B = Matrix6::Zero();
  B.topLeftCorner<3, 3>() = B.bottomRightCorner<3, 3>() = R;
  return B;
}

void Put(const Scene& scene, const PlantState& x, mjData* d) {
  const SceneIndex& i = scene.index();
  mj_resetData(scene.model(), d);
  for (int k = 0; k < 3; ++k) {
    d->qpos[i.base_qpos[k]] = x.base(k);
    d->qvel[i.base_dof[k]] = x.base_rate(k);
  }
  for (int k = 0; k < kN; ++k) {
    d->qpos[i.arm_qpos[k]] = x.q(k);
    d->qvel[i.arm_dof[k]] = x.qd(k);
  }
  mj_forward(scene.model(), d);
}

MeasuredState Measured(const Scene& scene, const PlantState& x, const mjData* d) {
  MeasuredState m;
  m.Resize(kN);
  m.q = x.q;
  m.qd = x.qd;
  m.base = TrueBaseState(scene, d);
  return m;
}

Matrix6 WorldJacobian(const Scene& scene, const mjData* d) {
  const mjModel* m = scene.model();
  std::vector<mjtNum> jp(3 * m->nv), jr(3 * m->nv);
  mj_jacSite(m, d, jp.data(), jr.data(), scene.index().site_tool);
  Matrix6 J;
  for (int c = 0; c < kN; ++c) {
    for (int k = 0; k < 3; ++k) {
      J(k, c) = jp[k * m->nv + scene.index().arm_dof[c]];
      J(3 + k, c) = jr[k * m->nv + scene.index().arm_dof[c]];
    }
  }
  return J;
}

Vector6 SiteTwist(const Scene& scene, const mjData* d) {
  mjtNum w[6];
  mj_objectVelocity(scene.model(), d, mjOBJ_SITE, scene.index().site_tool, w, 0);
  Vector6 V;
  V << w[3], w[4], w[5], w[0], w[1], w[2];
  return V;
}

Matrix6 Derivative(const Scene& scene, const PlantState& x,
                   const std::function<Matrix6(const mjData*)>& f) {
  const double h = 1e-6;
  mjData* d = mj_makeData(scene.model());
  PlantState ahead = x, behind = x;
  ahead.base += h * x.base_rate;
  behind.base -= h * x.base_rate;
  ahead.q += h * x.qd;
  behind.q -= h * x.qd;
  Put(scene, ahead, d);
  const Matrix6 plus = f(d);
  Put(scene, behind, d);
  const Matrix6 minus = f(d);
  mj_deleteData(d);
  return (plus - minus) / (2.0 * h);
}

Vector6 ArmBias(const Scene& scene, const PlantState& x, const Vector6& qd_arm) {
  PlantState still = x;
  still.base_rate.setZero();
  still.qd = qd_arm;
  mjData* d = mj_makeData(scene.model());
  Put(scene, still, d);
  std::vector<mjtNum> bias(scene.model()->nv);
  mj_rne(scene.model(), d, 0, bias.data());
  Vector6 b;
  for (int k = 0; k < kN; ++k) b(k) = bias[scene.index().arm_dof[k]];
  mj_deleteData(d);
  return b;
}

Eigen::Vector3d Log(const Eigen::Matrix3d& R) {
  const double angle = std::acos(std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0));
  const Eigen::Vector3d vee(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return angle < 1e-12 ? Eigen::Vector3d(vee / 2.0)
                       : Eigen::Vector3d(vee * angle / (2.0 * std::sin(angle)));
}

}  // namespace mmbench::testing
