// Parallel force/position control (Chiaverini and Sciavicco, IEEE Trans. Robotics and
// Automation 9(4), 1993): a position PD, an impedance on every axis, and in parallel a force PI
// on the force-controlled axes whose integral action dominates it, so that along the constraint
// the force error vanishes whatever the position error. In the arm's mount {A}, as C4, with
// the nominal task-space model M0, C0, G0 (docs/controllers.md), e = x - x_d, the force error
// e_f = f_d - f_w in {I} (f_w = -f_e: the tool's wrench on the environment) and S the
// force-controlled axes (K_f,i != 0):
//
//   z      <- z + T S e_f                               (z_i = 0 while axis i is free)
//   f_F    =  S (K_F e_f + K_I z)                       the force PI, in {I}
//   f      =  M0 xdd_d - D e_dot - K_P e + B f_F + C0 xd_d + G0 - f_e
//   tau    =  clip(J^T f)   (n > 6: + N^T tau_0, the posture as C1-C4 hold it)
//
// with B = diag(R_AI, R_AI). It is Chiaverini and Sciavicco's law with the force loop's output
// x_F = K_P^-1 f_F written as a wrench, under inverse dynamics: M0 e_ddot + D e_dot + K_P e =
// B f_F, so at rest on a wall the integral leaves f_w = f_d.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <variant>

#include "controllers/controller.h"
#include "controllers/joint_pd_params.h"
#include "controllers/parallel_force_position_params.h"
#include "controllers/task_space.h"

namespace mmbench {

// Every term of one update, in {A} unless named, for an arm of N joints.
struct ParallelFpTerms {
  Matrix6 M0 = Matrix6::Zero(), C0 = Matrix6::Zero();
  Vector6 G0 = Vector6::Zero();
  Vector6 e = Vector6::Zero(), e_dot = Vector6::Zero();  // pose and twist errors
  Vector6 f_e = Vector6::Zero();                         // environment's wrench on the tool
  Vector6 e_f = Vector6::Zero();                         // force error, in {I}
  Vector6 z = Vector6::Zero();                           // its integral, in {I}
  Vector6 f_F = Vector6::Zero();                         // the force PI's wrench, in {I}
  Vector6 f = Vector6::Zero();                           // commanded wrench, before the limits
};

class ParallelForcePositionController final : public Controller {
 public:
  // `null_space`: the posture's joint PD of an arm of more than six joints (joint_pd's gains)
  ParallelForcePositionController(const ParallelFpConfig& config,
                                  const JointPdConfig& null_space = {});

  void Configure(const ControllerContext& context) override;
  void Reset(const MeasuredState& state) override;
  void Update(const MeasuredState& state, const TaskReference& reference,
              Eigen::VectorXd& tau) noexcept override;

  const ParallelFpTerms& terms() const { return t_; }

 private:
  template <int N>
  void UpdateOf(const MeasuredState& state, const TaskReference& reference,
                Eigen::VectorXd& tau) noexcept;

  ParallelFpConfig config_;
  JointPdConfig null_space_;
  ControllerContext context_;
  std::optional<NominalDynamics> dynamics_;
  NominalTerms terms_;
  Vector6 K_P_, D_;
  Eigen::VectorXd kp_null_, kd_null_;
  Vector6 z_ = Vector6::Zero();
  ParallelFpTerms t_;
};

}  // namespace mmbench
