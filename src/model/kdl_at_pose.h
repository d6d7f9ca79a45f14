// Orocos KDL 1.5.1's chain solvers evaluated at one joint position: each segment's pose and
// joint twist are computed once by SetPose and shared, where KDL's ChainDynParam,
// ChainJntToJacSolver and ChainJntToJacDotSolver each recompute them. Every term is computed in
// KDL's own operations and order, so each is that solver's result to the bit.
#pragma once

#include <Eigen/Core>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <vector>

namespace mmbench {

class KdlAtPose {
 public:
  // `chain` must outlive this; `gravity` is the root frame's, as ChainDynParam takes it
  KdlAtPose(const KDL::Chain& chain, const KDL::Vector& gravity);
  void SetPose(const KDL::JntArray& q);

  // ChainDynParam::JntToGravity; every output below is sized beforehand (n joints)
  void Gravity(Eigen::VectorXd& tau);
  // The Coriolis matrix by polarising KDL's quadratic form h(v) = C(q, v) v (JntToCoriolis):
  // column j is (h(qd + e_j) - h(qd + e_j - 2 e_j)) / 4, exact and Christoffel-consistent. A
  // probe of joint j shares the sweep of the segments before that joint with qd's own.
  void CoriolisMatrix(const Eigen::VectorXd& qd, Eigen::MatrixXd& C);
  // ChainJntToJacSolver::JntToJac and ChainFkSolverPos_recursive::JntToCart: the tip's
  // Jacobian (6 x n, rows [v; w]) and pose in the root frame
  void Jacobian(Eigen::MatrixXd& J, KDL::Frame& X_tip);
  // ChainJntToJacDotSolver::JntToJacDot in its hybrid representation, from Jacobian()'s `J`
  static void JacobianDot(const Eigen::MatrixXd& J, const Eigen::VectorXd& qd,
                          Eigen::MatrixXd& J_dot);

 private:
  struct Body {  // a segment's inertia
    explicit Body(const KDL::RigidBodyInertia& inertia);
    KDL::Wrench operator*(const KDL::Twist& t) const;
    double m;
    KDL::Vector h;  // m c
    KDL::RotationalInertia I;
  };
  struct Motion {  // a segment's velocity, acceleration and own force, in its frame
    KDL::Twist v, a;
    KDL::Wrench f;
  };
  // ChainIdSolver_RNE::CartToJnt's sweeps at no joint acceleration and no external wrench:
  // segment i's motion from its joint's twist `vj` and its parent's (null: the root, moving at
  // `ag`); the joint torques from the own forces of `head` before segment `split`, of `tail` on
  Motion Forward(unsigned int i, const KDL::Twist& vj, const KDL::Twist& ag,
                 const Motion* parent) const;
  void Backward(const std::vector<Motion>& head, const std::vector<Motion>& tail,
                unsigned int split, Eigen::VectorXd& tau) const;
  void Probe(unsigned int s, double rate, Eigen::VectorXd& h);

  const KDL::Chain& chain_;
  unsigned int n_segments_;
  KDL::Twist a_gravity_, a_none_;  // ChainIdSolver_RNE's ag for gravity, and for none
  std::vector<int> joint_;         // each segment's joint index, -1 where fixed
  std::vector<Body> body_;
  std::vector<double> q_;         // each segment's joint position, 0 where fixed
  std::vector<KDL::Frame> X_;     // each segment's pose in its parent's frame
  std::vector<KDL::Twist> unit_;  // each segment's twist at unit joint rate, parent frame
  std::vector<KDL::Twist> S_;     // the same in the segment's frame
  std::vector<KDL::Twist> vj_;    // its joint's twist at CoriolisMatrix's qd, segment frame
  std::vector<Motion> base_;      // the sweep at CoriolisMatrix's qd
  std::vector<Motion> probe_;     // a probe's sweep, or Gravity's
  Eigen::VectorXd h_plus_, h_minus_;
};

}  // namespace mmbench
