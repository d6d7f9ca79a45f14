// A controller plug-in for mmbench: a task-space PD with the desired wrench fed forward and the
// nominal gravity compensated,
//   tau = G + J_hat^T (K (x_d - x) + D (x_dot_d - x_dot) + f_d),  clipped to the torque limits,
// in the inertial frame {I}, x the tool pose and J_hat the tool Jacobian with the base's
// rotation (eq. (kine7) of the paper; mmbench/model/coupling.h). Its gains are the scenario's
// section task_pd.
#include <Eigen/Geometry>
#include <optional>

#include "controllers/plugin.h"
#include "model/coupling.h"

namespace {

struct TaskPdParams {
  double kp = 300.0;     // N/m
  double kd = 30.0;      // N s/m
  double kp_rot = 30.0;  // N m/rad
  double kd_rot = 3.0;   // N m s/rad
  bool force_feedforward = true;

  template <class V>
  void Visit(V& v) {
    v.Field("kp", kp, "translational stiffness (N/m)", mmbench::Check::Range(0.0, 1e5));
    v.Field("kd", kd, "translational damping (N s/m)", mmbench::Check::Range(0.0, 1e4));
    v.Field("kp_rot", kp_rot, "rotational stiffness (N m/rad)", mmbench::Check::Range(0.0, 1e4));
    v.Field("kd_rot", kd_rot, "rotational damping (N m s/rad)", mmbench::Check::Range(0.0, 1e3));
    v.Field("force_feedforward", force_feedforward, "add the desired wrench to the command");
  }
  // a stiffness without damping rings on the wall
  std::vector<mmbench::ParamProblem> CrossCheck(const mmbench::SectionFacts&) const {
    if (kp > 0.0 && kd == 0.0) return {{"kd", "must be above 0 when kp is"}};
    return {};
  }
};

class TaskPd final : public mmbench::Controller {
 public:
  explicit TaskPd(const TaskPdParams& p) : p_(p) {}

  void Configure(const mmbench::ControllerContext& context) override {
    context_ = context;
    dynamics_.emplace(*context.model);
    const int n = context.model->dof();
    terms_.Resize(n);
    coupling_.Resize(n);
  }
  void Reset(const mmbench::MeasuredState&) override {}

  void Update(const mmbench::MeasuredState& state, const mmbench::TaskReference& ref,
              Eigen::VectorXd& tau) noexcept override {
    dynamics_->Compute(state.q, state.qd, terms_);
    mmbench::ComputeCoupling(context_.X_BA, state.base, terms_, state.qd, coupling_);
    const Eigen::Isometry3d& X = coupling_.X_IT;
    const Eigen::AngleAxisd rotation(ref.R * X.linear().transpose());
    mmbench::Vector6 F;
    F.head<3>() =
        p_.kp * (ref.p - X.translation()) + p_.kd * (ref.V.head<3>() - coupling_.x_dot.head<3>());
    F.tail<3>() = p_.kp_rot * rotation.angle() * rotation.axis() +
                  p_.kd_rot * (ref.V.tail<3>() - coupling_.x_dot.tail<3>());
    if (p_.force_feedforward) F += ref.f;
    tau.noalias() = coupling_.J_hat.transpose() * F;
    tau += terms_.G;
    tau = tau.cwiseMax(-context_.torque_limit).cwiseMin(context_.torque_limit);
  }

 private:
  TaskPdParams p_;
  mmbench::ControllerContext context_;
  std::optional<mmbench::NominalDynamics> dynamics_;
  mmbench::NominalTerms terms_;
  mmbench::CouplingTerms coupling_;
};

}  // namespace

MMBENCH_PLUGIN(registrar) {
  registrar.AddSection<TaskPdParams>("task_pd", "the task-space PD plug-in's gains");
  registrar.AddController("task_pd", "task-space PD, desired wrench fed forward",
                          [](const mmbench::ParamSections& sections) {
                            return std::make_unique<TaskPd>(sections.Get<TaskPdParams>("task_pd"));
                          },
                          // what mmbench tune may search (docs/tuning.md)
                          {{"task_pd.kp", {}, 30.0, 10000.0, true, "stiffness (N/m)"},
                           {"task_pd.kd", {}, 1.0, 1000.0, true, "damping (N s/m)"},
                           {"task_pd.kp_rot", {}, 3.0, 1000.0, true, "rotational stiffness"},
                           {"task_pd.kd_rot", {}, 0.3, 100.0, true, "rotational damping"}});
}
