// Joint-space PD hold of the reset configuration q0, with the nominal gravity torques:
//   tau = G(q) + Kp (q0 - q) - Kd q_dot,  clipped to the actuator limits.
// The simplest controller: it proves the plant, the adapter and the loop before C1-C4.
#pragma once

#include <optional>

#include "controllers/controller.h"
#include "controllers/joint_pd_params.h"

namespace mmbench {

class JointPdHold final : public Controller {
 public:
  explicit JointPdHold(const JointPdConfig& config);

  void Configure(const ControllerContext& context) override;
  void Reset(const MeasuredState& state) override;
  void Update(const MeasuredState& state, const TaskReference& reference,
              Eigen::VectorXd& tau) noexcept override;

 private:
  JointPdConfig config_;
  Eigen::VectorXd kp_, kd_, q0_, limit_;
  std::optional<NominalDynamics> dynamics_;
  Eigen::VectorXd gravity_;
};

}  // namespace mmbench
