#include "model/nominal_model.h"

#include <kdl/chaindynparam.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <stdexcept>
#include <utility>

#include "model/kdl_at_pose.h"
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

KDL::Vector Gravity(const NominalModel& model) {
  const Eigen::Vector3d& g = model.options().gravity_A;
  return KDL::Vector(g.x(), g.y(), g.z());
}

}  // namespace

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
  explicit Scratch(int n) : q(n), mass(n) {}
  KDL::JntArray q;
  KDL::JntSpaceInertiaMatrix mass;
  KDL::Frame X_AT;
};

NominalDynamics::NominalDynamics(const NominalModel& model)
    : model_(model),
      chain_(model.chain()),
      dyn_(std::make_unique<KDL::ChainDynParam>(chain_, Gravity(model))),
      at_pose_(std::make_unique<KdlAtPose>(chain_, Gravity(model))),
      s_(std::make_unique<Scratch>(model.dof())) {}

NominalDynamics::~NominalDynamics() = default;

void NominalDynamics::Compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                              NominalTerms& out) {
  Scratch& s = *s_;
  s.q.data = q;
  at_pose_->SetPose(s.q);

  // inertia, with the rotor inertia on the diagonal
  dyn_->JntToMass(s.q, s.mass);
  out.M = s.mass.data;
  const std::vector<double>& armature = model_.options().armature;
  for (int i = 0; i < static_cast<int>(armature.size()); ++i) out.M(i, i) += armature[i];

  at_pose_->CoriolisMatrix(qd, out.C);
  at_pose_->Gravity(out.G);

  // tool pose, Jacobian and its derivative (reference point: the tool, frame: {A})
  at_pose_->Jacobian(out.J, s.X_AT);
  KdlAtPose::JacobianDot(out.J, qd, out.Jdot);
  out.X_AT = ToEigen(s.X_AT);
}

void NominalDynamics::ComputeGravity(const Eigen::VectorXd& q, Eigen::VectorXd& G) {
  s_->q.data = q;
  at_pose_->SetPose(s_->q);
  at_pose_->Gravity(G);
}

}  // namespace mmbench
