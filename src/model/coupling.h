// Kinematics of the arm on the moving base, paper eqs. (kine1), (kine7):
//   x_dot = eta_dot + J_hat q_dot + d,   J_hat = diag(R_IA, R_IA) J_A,   d = [w_IB x P_I; 0],
// with P_I the tool point relative to the base origin, in {I}. d uses the base's angular
// velocity w_IB (docs/paper_facts.md#inconsistencies, item 1).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/nominal_model.h"

namespace mmbench {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// The base's pose and twist in the inertial frame {I}.
struct BaseState {
  Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
  Vector6 V_IB = Vector6::Zero();  // [linear velocity of the base origin; angular velocity], in {I}
};

// The terms of eq. (kine7) at one state.
struct CouplingTerms {
  Eigen::Isometry3d X_IT = Eigen::Isometry3d::Identity();  // tool pose in {I}
  Eigen::Vector3d p_BT_I = Eigen::Vector3d::Zero();        // P_I: tool relative to the base, in {I}
  Eigen::MatrixXd J_hat;                                   // 6 x n, in {I}
  Vector6 d = Vector6::Zero();
  Vector6 x_dot = Vector6::Zero();  // tool twist [v; w] in {I}

  void Resize(int n) { J_hat.setZero(6, n); }
};

// Evaluates eq. (kine7) from the nominal terms (computed at q), the joint rates and the base
// state; X_BA is the arm's mount pose on the base. Real-time safe.
void ComputeCoupling(const Eigen::Isometry3d& X_BA, const BaseState& base,
                     const NominalTerms& nominal, const Eigen::VectorXd& qd, CouplingTerms& out);

}  // namespace mmbench
