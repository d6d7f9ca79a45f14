#include "model/nominal_model.h"

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntarrayvel.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <stdexcept>
#include <utility>

#include "model/kdl_eigen.h"
#include "model/urdf_chain.h"

namespace mmbench {
namespace {

// the chain with every inertia scaled and the payload added to the last segment
KDL::Chain ApplyOptions(const KDL::Chain& in, const NominalModelOptions& o) {
  if (in.getNrOfSegments() == 0) throw std::runtime_error("nominal model: the chain is empty");
  if (!(o.mass_scale > 0.0)) {
    throw std::runtime_error("nominal model: mass_scale must be > 0, got " +
                             std::to_string(o.mass_scale));
  }
  if (o.payload_mass < 0.0) {
    throw std::runtime_error("nominal model: payload_mass must be >= 0, got " +
                             std::to_string(o.payload_mass));
  }
  if (!o.armature.empty() && o.armature.size() != in.getNrOfJoints()) {
    throw std::runtime_error("nominal model: armature needs " + std::to_string(in.getNrOfJoints()) +
                             " values, got " + std::to_string(o.armature.size()));
  }
  KDL::Chain out;
  const unsigned int last = in.getNrOfSegments() - 1;
  for (unsigned int i = 0; i < in.getNrOfSegments(); ++i) {
    const KDL::Segment& s = in.getSegment(i);
    KDL::RigidBodyInertia I = o.mass_scale * s.getInertia();
    if (i == last) I = I + KDL::RigidBodyInertia(o.payload_mass, KDL::Vector::Zero());
    out.addSegment(KDL::Segment(s.getName(), s.getJoint(), s.getFrameToTip(), I));
  }
  return out;
}

}  // namespace

CoriolisProbes::CoriolisProbes(const KDL::Chain& chain)
    : chain_(chain),
      n_segments_(chain.getNrOfSegments()),
      q_(n_segments_),
      X_(n_segments_),
      S_(n_segments_),
      v_(n_segments_),
      a_(n_segments_),
      f_(n_segments_) {}

// ChainIdSolver_RNE::CartToJnt of KDL 1.5.1 as ChainDynParam::JntToCoriolis calls it: no
// gravity, no joint acceleration, no external wrench; each term written as KDL writes it
void CoriolisProbes::SetPose(const KDL::JntArray& q) {
  unsigned int j = 0;
  for (unsigned int i = 0; i < n_segments_; ++i) {
    const KDL::Segment& segment = chain_.getSegment(i);
    q_[i] = segment.getJoint().getType() != KDL::Joint::Fixed ? q(j++) : 0.0;
    X_[i] = segment.pose(q_[i]);
    S_[i] = X_[i].M.Inverse(segment.twist(q_[i], 1.0));
  }
  a0_ = X_[0].Inverse(-KDL::Twist(KDL::Vector::Zero(), KDL::Vector::Zero()));
}

void CoriolisProbes::Torques(const KDL::JntArray& qd, KDL::JntArray& tau) {
  unsigned int j = 0;
  for (unsigned int i = 0; i < n_segments_; ++i) {
    const KDL::Segment& segment = chain_.getSegment(i);
    const double qd_ = segment.getJoint().getType() != KDL::Joint::Fixed ? qd(j++) : 0.0;
    const KDL::Twist vj = X_[i].M.Inverse(segment.twist(q_[i], qd_));
    if (i == 0) {
      v_[i] = vj;
      a_[i] = a0_ + S_[i] * 0.0 + v_[i] * vj;
    } else {
      v_[i] = X_[i].Inverse(v_[i - 1]) + vj;
      a_[i] = X_[i].Inverse(a_[i - 1]) + S_[i] * 0.0 + v_[i] * vj;
    }
    const KDL::RigidBodyInertia& I = segment.getInertia();
    f_[i] = I * a_[i] + v_[i] * (I * v_[i]) - KDL::Wrench::Zero();
  }
  j = chain_.getNrOfJoints() - 1;
  for (int i = static_cast<int>(n_segments_) - 1; i >= 0; --i) {
    const KDL::Segment& segment = chain_.getSegment(i);
    if (segment.getJoint().getType() != KDL::Joint::Fixed) {
      tau(j) = dot(S_[i], f_[i]);
      tau(j) += segment.getJoint().getInertia() * 0.0;
      --j;
    }
    if (i != 0) f_[i - 1] = f_[i - 1] + X_[i] * f_[i];
  }
}

NominalModel::NominalModel(const KDL::Chain& chain, NominalModelOptions options)
    : chain_(ApplyOptions(chain, options)), options_(std::move(options)) {}

NominalModel NominalModel::FromUrdfFile(const std::string& path, NominalModelOptions options) {
  const KDL::Chain chain = ChainFromUrdfFile(path, options.root_link, options.tip_link);
  return NominalModel(chain, std::move(options));
}

void NominalTerms::Resize(int n) {
  M.setZero(n, n);
  C.setZero(n, n);
  G.setZero(n);
  J.setZero(6, n);
  Jdot.setZero(6, n);
  X_AT.setIdentity();
}

struct NominalDynamics::Scratch {
  explicit Scratch(int n)
      : q(n),
        qd(n),
        probe(n),
        h_plus(n),
        h_minus(n),
        grav(n),
        mass(n),
        jac(n),
        jacdot(n),
        q_qd(n) {}
  KDL::JntArray q, qd, probe, h_plus, h_minus, grav;
  KDL::JntSpaceInertiaMatrix mass;
  KDL::Jacobian jac, jacdot;
  KDL::JntArrayVel q_qd;
  KDL::Frame X_AT;
};

NominalDynamics::NominalDynamics(const NominalModel& model)
    : model_(model),
      chain_(model.chain()),
      dyn_(std::make_unique<KDL::ChainDynParam>(
          chain_, KDL::Vector(model.options().gravity_A.x(), model.options().gravity_A.y(),
                              model.options().gravity_A.z()))),
      fk_(std::make_unique<KDL::ChainFkSolverPos_recursive>(chain_)),
      jac_(std::make_unique<KDL::ChainJntToJacSolver>(chain_)),
      jacdot_(std::make_unique<KDL::ChainJntToJacDotSolver>(chain_)),
      coriolis_(chain_),
      s_(std::make_unique<Scratch>(model.dof())) {
  jacdot_->setHybridRepresentation();
}

NominalDynamics::~NominalDynamics() = default;

void NominalDynamics::Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              NominalTerms& out) {
  Scratch& s = *s_;
  const int n = model_.dof();
  s.q.data = q;
  s.qd.data = qd;

  // inertia, with the rotor inertia on the diagonal
  dyn_->JntToMass(s.q, s.mass);
  out.M = s.mass.data;
  const std::vector<double>& armature = model_.options().armature;
  for (int i = 0; i < static_cast<int>(armature.size()); ++i) out.M(i, i) += armature[i];

  // Coriolis matrix by polarising the quadratic form h(v) = C(q, v) v that KDL evaluates:
  // C(q, qd) e_j = (h(qd + e_j) - h(qd - e_j)) / 4, which is exact and Christoffel-consistent.
  coriolis_.SetPose(s.q);
  for (int j = 0; j < n; ++j) {
    s.probe.data = qd;
    s.probe(j) += 1.0;
    coriolis_.Torques(s.probe, s.h_plus);
    s.probe(j) -= 2.0;
    coriolis_.Torques(s.probe, s.h_minus);
    out.C.col(j) = 0.25 * (s.h_plus.data - s.h_minus.data);
  }

  ComputeGravity(q, out.G);

  // tool pose, Jacobian and its derivative (reference point: the tool, frame: {A})
  fk_->JntToCart(s.q, s.X_AT);
  jac_->JntToJac(s.q, s.jac);
  out.J = s.jac.data;
  s.q_qd.q.data = q;
  s.q_qd.qdot.data = qd;
  jacdot_->JntToJacDot(s.q_qd, s.jacdot);
  out.Jdot = s.jacdot.data;

  out.X_AT = ToEigen(s.X_AT);
}

void NominalDynamics::ComputeGravity(const Eigen::VectorXd& q, Eigen::VectorXd& G) {
  s_->q.data = q;
  dyn_->JntToGravity(s_->q, s_->grav);
  G = s_->grav.data;
}

}  // namespace mmbench
