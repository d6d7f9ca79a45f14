#include "model/coupling.h"

namespace mmbench {

void ComputeCoupling(const Eigen::Isometry3d& X_BA, const BaseState& base,
                     const NominalTerms& nominal, const Eigen::VectorXd& qd, CouplingTerms& out) {
  const Eigen::Isometry3d X_IA = base.X_IB * X_BA;
  out.X_IT = X_IA * nominal.X_AT;
  out.p_BT_I = out.X_IT.translation() - base.X_IB.translation();

  const Eigen::Matrix3d R_IA = X_IA.linear();
  const int n = static_cast<int>(qd.size());
  out.J_hat.topRows<3>().noalias() = R_IA * nominal.J.topRows<3>();
  out.J_hat.bottomRows<3>().noalias() = R_IA * nominal.J.bottomRows<3>();

  const Eigen::Vector3d w_IB = base.V_IB.tail<3>();
  out.d.head<3>() = w_IB.cross(out.p_BT_I);
  out.d.tail<3>().setZero();
  out.x_dot = base.V_IB + out.d;
  for (int j = 0; j < n; ++j) out.x_dot += out.J_hat.col(j) * qd(j);
}

}  // namespace mmbench
