#include "model/base_reaction.h"

#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <vector>

namespace mmbench {
namespace {

constexpr int kBaseJoints = 3;  // x, y, yaw

// the arm's chain behind the base's virtual joints and the mount
KDL::Chain OnTheBase(const KDL::Chain& arm, const Eigen::Isometry3d& X_BA) {
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("base_x", KDL::Joint("base_x", KDL::Joint::TransX)));
  chain.addSegment(KDL::Segment("base_y", KDL::Joint("base_y", KDL::Joint::TransY)));
  KDL::Frame mount;
  for (int r = 0; r < 3; ++r) {
    mount.p(r) = X_BA.translation()(r);
    for (int c = 0; c < 3; ++c) mount.M(r, c) = X_BA.linear()(r, c);
  }
  chain.addSegment(KDL::Segment("base_yaw", KDL::Joint("base_yaw", KDL::Joint::RotZ), mount));
  chain.addChain(arm);
  return chain;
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
    : s_(std::make_unique<Solver>(model.chain(), X_BA)) {}

BaseReaction::~BaseReaction() = default;

void BaseReaction::Torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const BaseMotion& base, Eigen::VectorXd& tau_c) {
  Solver& s = *s_;
  const int n = static_cast<int>(q.size());
  const Eigen::Isometry3d& X_IB = base.state.X_IB;
  s.q(0) = X_IB.translation().x();
  s.q(1) = X_IB.translation().y();
  s.q(2) = std::atan2(X_IB.linear()(1, 0), X_IB.linear()(0, 0));
  s.q.data.tail(n) = q;
  // M_qb eta_dd + h(q, qd, eta_dot), the arm at rest in acceleration
  s.qd(0) = base.state.V_IB(0);
  s.qd(1) = base.state.V_IB(1);
  s.qd(2) = base.state.V_IB(5);
  s.qd.data.tail(n) = qd;
  s.qdd.data.setZero();
  s.qdd(0) = base.A_IB(0);
  s.qdd(1) = base.A_IB(1);
  s.qdd(2) = base.A_IB(5);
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
