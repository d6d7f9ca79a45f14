#include "model/kdl_at_pose.h"

#include <kdl/articulatedbodyinertia.hpp>

namespace mmbench {
namespace {

KDL::Twist Column(const Eigen::MatrixXd& J, int c) {
  return KDL::Twist(KDL::Vector(J(0, c), J(1, c), J(2, c)), KDL::Vector(J(3, c), J(4, c), J(5, c)));
}

void SetColumn(Eigen::MatrixXd& J, int c, const KDL::Twist& t) {
  for (int r = 0; r < 3; ++r) {
    J(r, c) = t.vel(r);
    J(r + 3, c) = t.rot(r);
  }
}

// ChainJntToJacDotSolver::getPartialDerivativeHybrid: d(column i)/d(q_j)
KDL::Twist PartialHybrid(const Eigen::MatrixXd& J, int j, int i) {
  const KDL::Twist jac_j = Column(J, j), jac_i = Column(J, i);
  KDL::Twist t = KDL::Twist::Zero();
  if (j < i) {
    t.vel = jac_j.rot * jac_i.vel;
    t.rot = jac_j.rot * jac_i.rot;
  } else if (j > i) {
    t.vel = -jac_j.vel * jac_i.rot;
  } else {
    t.vel = jac_i.rot * jac_i.vel;
  }
  return t;
}

}  // namespace

// the segment's m, h and I as RigidBodyInertia keeps them: h read back from the skew matrix
// that ArticulatedBodyInertia copies it into, exactly
KdlAtPose::Body::Body(const KDL::RigidBodyInertia& inertia)
    : m(inertia.getMass()), I(inertia.getRotationalInertia()) {
  const KDL::ArticulatedBodyInertia skew(inertia);
  h = KDL::Vector(skew.H(2, 1), skew.H(0, 2), skew.H(1, 0));
}

// operator*(RigidBodyInertia, Twist) and RotationalInertia::operator*(Vector), inlined
KDL::Wrench KdlAtPose::Body::operator*(const KDL::Twist& t) const {
  KDL::Vector I_w;
  Eigen::Map<Eigen::Vector3d>(I_w.data) =
      Eigen::Map<const Eigen::Matrix3d>(I.data) * Eigen::Map<const Eigen::Vector3d>(t.rot.data);
  return KDL::Wrench(m * t.vel - h * t.rot, I_w + h * t.vel);
}

KdlAtPose::KdlAtPose(const KDL::Chain& chain, const KDL::Vector& gravity)
    : chain_(chain),
      n_segments_(chain.getNrOfSegments()),
      a_gravity_(-KDL::Twist(gravity, KDL::Vector::Zero())),
      a_none_(-KDL::Twist(KDL::Vector::Zero(), KDL::Vector::Zero())),
      joint_(n_segments_),
      q_(n_segments_),
      X_(n_segments_),
      unit_(n_segments_),
      S_(n_segments_),
      vj_(n_segments_),
      base_(n_segments_),
      probe_(n_segments_),
      h_plus_(chain.getNrOfJoints()),
      h_minus_(chain.getNrOfJoints()) {
  int j = 0;
  for (unsigned int i = 0; i < n_segments_; ++i) {
    const KDL::Segment& segment = chain.getSegment(i);
    joint_[i] = segment.getJoint().getType() != KDL::Joint::Fixed ? j++ : -1;
    body_.emplace_back(segment.getInertia());
  }
}

void KdlAtPose::SetPose(const KDL::JntArray& q) {
  for (unsigned int i = 0; i < n_segments_; ++i) {
    const KDL::Segment& segment = chain_.getSegment(i);
    q_[i] = joint_[i] >= 0 ? q(joint_[i]) : 0.0;
    X_[i] = segment.pose(q_[i]);
    unit_[i] = segment.twist(q_[i], 1.0);
    S_[i] = X_[i].M.Inverse(unit_[i]);
  }
}

KdlAtPose::Motion KdlAtPose::Forward(unsigned int i, const KDL::Twist& vj, const KDL::Twist& ag,
                                     const Motion* parent) const {
  Motion m;
  if (parent == nullptr) {
    m.v = vj;
    m.a = X_[i].Inverse(ag) + S_[i] * 0.0 + m.v * vj;
  } else {
    m.v = X_[i].Inverse(parent->v) + vj;
    m.a = X_[i].Inverse(parent->a) + S_[i] * 0.0 + m.v * vj;
  }
  const Body& I = body_[i];
  m.f = I * m.a + m.v * (I * m.v) - KDL::Wrench::Zero();
  return m;
}

void KdlAtPose::Backward(const std::vector<Motion>& head, const std::vector<Motion>& tail,
                         unsigned int split, Eigen::VectorXd& tau) const {
  const auto own = [&](unsigned int i) -> const KDL::Wrench& {
    return i < split ? head[i].f : tail[i].f;
  };
  KDL::Wrench f = own(n_segments_ - 1);
  for (int i = static_cast<int>(n_segments_) - 1; i >= 0; --i) {
    if (joint_[i] >= 0) {
      tau(joint_[i]) = dot(S_[i], f);
      tau(joint_[i]) += chain_.getSegment(i).getJoint().getInertia() * 0.0;
    }
    if (i != 0) f = own(i - 1) + X_[i] * f;
  }
}

void KdlAtPose::Gravity(Eigen::VectorXd& tau) {
  for (unsigned int i = 0; i < n_segments_; ++i) {
    const KDL::Twist vj = X_[i].M.Inverse(chain_.getSegment(i).twist(q_[i], 0.0));
    probe_[i] = Forward(i, vj, a_gravity_, i == 0 ? nullptr : &probe_[i - 1]);
  }
  Backward(probe_, probe_, 0, tau);
}

void KdlAtPose::CoriolisMatrix(const Eigen::VectorXd& qd, Eigen::MatrixXd& C) {
  for (unsigned int i = 0; i < n_segments_; ++i) {
    const double qd_i = joint_[i] >= 0 ? qd(joint_[i]) : 0.0;
    vj_[i] = X_[i].M.Inverse(chain_.getSegment(i).twist(q_[i], qd_i));
    base_[i] = Forward(i, vj_[i], a_none_, i == 0 ? nullptr : &base_[i - 1]);
  }
  for (unsigned int s = 0; s < n_segments_; ++s) {
    const int j = joint_[s];
    if (j < 0) continue;
    const double plus = qd(j) + 1.0;  // the probe's rate as qd(j) += 1, then -= 2
    Probe(s, plus, h_plus_);
    Probe(s, plus - 2.0, h_minus_);
    C.col(j) = 0.25 * (h_plus_ - h_minus_);
  }
}

// h at qd with segment s's joint at `rate`: the segments before s move as at qd
void KdlAtPose::Probe(unsigned int s, double rate, Eigen::VectorXd& h) {
  const KDL::Twist vj = X_[s].M.Inverse(chain_.getSegment(s).twist(q_[s], rate));
  probe_[s] = Forward(s, vj, a_none_, s == 0 ? nullptr : &base_[s - 1]);
  for (unsigned int i = s + 1; i < n_segments_; ++i) {
    probe_[i] = Forward(i, vj_[i], a_none_, &probe_[i - 1]);
  }
  Backward(base_, probe_, s, h);
}

void KdlAtPose::Jacobian(Eigen::MatrixXd& J, KDL::Frame& X_tip) {
  J.setZero();
  KDL::Frame T = KDL::Frame::Identity();
  int set = 0;  // the columns so far; the rest stay zero as KDL's do when moved
  for (unsigned int i = 0; i < n_segments_; ++i) {
    const KDL::Frame total = T * X_[i];
    const KDL::Vector d = total.p - T.p;  // every column moves its reference point to the tip
    for (int c = 0; c < set; ++c) SetColumn(J, c, Column(J, c).RefPoint(d));
    if (joint_[i] >= 0) SetColumn(J, set++, T.M * unit_[i]);
    T = total;
  }
  X_tip = T;
}

void KdlAtPose::JacobianDot(const Eigen::MatrixXd& J, const Eigen::VectorXd& qd,
                            Eigen::MatrixXd& J_dot) {
  const int n = static_cast<int>(J.cols());
  J_dot.setZero();
  for (int i = 0; i < n; ++i) {
    KDL::Twist column = KDL::Twist::Zero();
    for (int j = 0; j < n; ++j) column += PartialHybrid(J, j, i) * qd(j);
    SetColumn(J_dot, i, column);
  }
}

}  // namespace mmbench
