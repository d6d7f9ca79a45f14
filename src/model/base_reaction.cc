#include "model/base_reaction.h"

#include <algorithm>
#include <cmath>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <vector>

#include "model/kdl_eigen.h"

namespace mmbench {
namespace {

constexpr int kBaseJoints = 6;  // x, y, z, then the turns about x, y and z

// the arm's chain behind the base's virtual joints and the mount: R_IB = R_x(a) R_y(b) R_z(c),
// the last turn carrying the mount, so that a level base meets the planar chain's operations
KDL::Chain OnTheBase(const KDL::Chain& arm, const Eigen::Isometry3d& X_BA) {
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("base_x", KDL::Joint("base_x", KDL::Joint::TransX)));
  chain.addSegment(KDL::Segment("base_y", KDL::Joint("base_y", KDL::Joint::TransY)));
  chain.addSegment(KDL::Segment("base_z", KDL::Joint("base_z", KDL::Joint::TransZ)));
  chain.addSegment(KDL::Segment("base_rx", KDL::Joint("base_rx", KDL::Joint::RotX)));
  chain.addSegment(KDL::Segment("base_ry", KDL::Joint("base_ry", KDL::Joint::RotY)));
  chain.addSegment(
      KDL::Segment("base_rz", KDL::Joint("base_rz", KDL::Joint::RotZ), ToKdl(X_BA)));
  chain.addChain(arm);
  return chain;
}

// the rates of the turns (a, b, c) that give the angular velocity w in {I}:
// w = a' e_x + b' R_x(a) e_y + c' R_x(a) R_y(b) e_z
Eigen::Vector3d TurnRates(double a, double b, const Eigen::Vector3d& w) {
  const double ca = std::cos(a), sa = std::sin(a);
  const double c_dot = (w.z() * ca - w.y() * sa) / std::cos(b);
  return {w.x() - c_dot * std::sin(b), w.y() * ca + w.z() * sa, c_dot};
}

}  // namespace

struct BaseReaction::Solver {
  Solver(const KDL::Chain& arm, const Eigen::Isometry3d& X_BA)
      : chain(OnTheBase(arm, X_BA)),
        rne(chain, KDL::Vector::Zero()),
        q(chain.getNrOfJoints()),
        qd(chain.getNrOfJoints()),
        qdd(chain.getNrOfJoints()),
        moving(chain.getNrOfJoints()),
        still(chain.getNrOfJoints()),
        wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero()) {}
  KDL::Chain chain;
  KDL::ChainIdSolver_RNE rne;
  KDL::JntArray q, qd, qdd, moving, still;
  std::vector<KDL::Wrench> wrenches;
};

BaseReaction::BaseReaction(const NominalModel& model, const Eigen::Isometry3d& X_BA)
    : s_(std::make_unique<Solver>(model.chain(), X_BA)),
      g_B_(X_BA.linear() * model.options().gravity_A) {}

BaseReaction::~BaseReaction() = default;

void BaseReaction::Torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const BaseMotion& base, Eigen::VectorXd& tau_c) {
  Solver& s = *s_;
  const int n = static_cast<int>(q.size());
  const Eigen::Isometry3d& X_IB = base.state.X_IB;
  const Eigen::Matrix3d& R = X_IB.linear();
  // the turns of R_IB = R_x(a) R_y(b) R_z(c)
  const double b = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  const double a = std::atan2(-R(1, 2), R(2, 2));
  s.q.data.head<3>() = X_IB.translation();
  s.q(3) = a;
  s.q(4) = b;
  s.q(5) = std::atan2(-R(0, 1), R(0, 0));
  s.q.data.tail(n) = q;
  // M_qb eta_dd + h(q, qd, eta_dot), the arm at rest in acceleration
  const Eigen::Vector3d w = base.state.V_IB.tail<3>();
  const Eigen::Vector3d rates = TurnRates(a, b, w);
  s.qd.data.head<3>() = base.state.V_IB.head<3>();
  s.qd.data.segment<3>(3) = rates;
  s.qd.data.tail(n) = qd;
  s.qdd.data.setZero();
  // the gravity the nominal model leaves out: the world's, less the nominal's turned with the
  // base, g_I - R_IB g_B, which acts as the base accelerating by its opposite; R_22 - 1 written
  // as -(R_02^2 + R_12^2) / (1 + R_22), exactly 0 on a level base
  const double gI = -g_B_.norm();
  const Eigen::Vector3d tilt_gravity =
      Eigen::Vector3d(
          -R(0, 2) * g_B_.z(), -R(1, 2) * g_B_.z(),
          gI - g_B_.z() + g_B_.z() * (R(0, 2) * R(0, 2) + R(1, 2) * R(1, 2)) / (1.0 + R(2, 2))) -
      R.col(0) * g_B_.x() - R.col(1) * g_B_.y();
  s.qdd.data.head<3>() = base.A_IB.head<3>() - tilt_gravity;
  // alpha = E rates_dot + the turning of the turns' axes by the turns before them
  const Eigen::Vector3d u1 = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d u2(0.0, std::cos(a), std::sin(a));
  const Eigen::Vector3d u3 = R.col(2);
  const Eigen::Vector3d w1 = rates(0) * u1, w2 = rates(1) * u2, w3 = rates(2) * u3;
  s.qdd.data.segment<3>(3) =
      TurnRates(a, b, base.A_IB.tail<3>() - w1.cross(w2) - (w1 + w2).cross(w3));
  s.rne.CartToJnt(s.q, s.qd, s.qdd, s.wrenches, s.moving);
  // less Cq(q, qd) qd: the same with the base still
  s.qd.data.head<kBaseJoints>().setZero();
  s.qdd.data.setZero();
  s.rne.CartToJnt(s.q, s.qd, s.qdd, s.wrenches, s.still);
  tau_c = s.moving.data.tail(n) - s.still.data.tail(n);
}

void BaseShareOfToolTwist(const CouplingTerms& c, const BaseMotion& base, Vector6& v_b,
                          Vector6& v_b_dot) {
  const Eigen::Vector3d w = base.state.V_IB.tail<3>(), alpha = base.A_IB.tail<3>();
  const Eigen::Vector3d& P = c.p_BT_I;
  const Eigen::Vector3d P_dot = c.x_dot.head<3>() - base.state.V_IB.head<3>();
  v_b = base.state.V_IB;
  v_b.head<3>() += w.cross(P);
  v_b_dot.head<3>() = base.A_IB.head<3>() + alpha.cross(P) + w.cross(P_dot);
  v_b_dot.tail<3>() = alpha;
}

}  // namespace mmbench
