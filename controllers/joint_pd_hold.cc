#include "controllers/joint_pd_hold.h"

#include <stdexcept>

namespace mmbench {

JointPdHold::JointPdHold(const JointPdConfig& config) : config_(config) {}

void JointPdHold::Configure(const ControllerContext& context) {
  const int n = context.model->dof();
  if (n != static_cast<int>(config_.kp.size())) {
    throw std::runtime_error("joint_pd: the gains have " + std::to_string(config_.kp.size()) +
                             " entries but the robot has " + std::to_string(n) + " joints");
  }
  kp_ = Eigen::Map<const Eigen::VectorXd>(config_.kp.data(), n);
  kd_ = Eigen::Map<const Eigen::VectorXd>(config_.kd.data(), n);
  q0_ = context.q_initial;
  limit_ = context.torque_limit;
  dynamics_.emplace(*context.model);
  gravity_.setZero(n);
}

void JointPdHold::Reset(const MeasuredState& state) { q0_ = state.q; }

void JointPdHold::Update(const MeasuredState& state, const TaskReference&,
                         Eigen::VectorXd& tau) noexcept {
  dynamics_->ComputeGravity(state.q, gravity_);
  tau = gravity_ + kp_.cwiseProduct(q0_ - state.q) - kd_.cwiseProduct(state.qd);
  tau = tau.cwiseMax(-limit_).cwiseMin(limit_);
}

}  // namespace mmbench
