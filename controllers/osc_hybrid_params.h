// The parameters of the operational-space hybrid force/motion controller (controller
// osc_hybrid), section osc_hybrid of a scenario; names as Isaac Lab's
// OperationalSpaceControllerCfg has them (docs/controllers.md#operational-space-hybrid-
// forcemotion-control-osc_hybrid gives the rule behind each default).
#pragma once

#include <array>

#include "config/fields.h"
#include "config/param_sections.h"

namespace mmbench {

constexpr const char* kOscHybridSection = "osc_hybrid";

struct OscHybridConfig {
  // motion control of the free axes of {I}, per unit task-space mass: x_ddot* = -K e - D e_dot,
  // D = 2 zeta sqrt(K); 100 s^-2 and zeta 1 are Isaac Lab's defaults (10 rad/s, critically
  // damped)
  std::array<double, 6> motion_stiffness_task{100.0, 100.0, 100.0, 100.0, 100.0, 100.0};
  std::array<double, 6> motion_damping_ratio_task{1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  // closed-loop force control of the selected axes: f_d + kp e_f + ki int(e_f) less the task
  // mass times force_damping times the tool's velocity (Khatib's K_vf)
  double contact_wrench_stiffness_task = 5.0;  // kp (-)
  double contact_wrench_integral_task = 16.0;  // ki (1/s)
  double contact_damping_task = 20.0;          // K_vf (1/s)
  double contact_integral_limit = 20.0;        // |ki int(e_f)| at most this (N; N m)
  // posture control of a redundant arm's null space towards its start configuration, per unit
  // joint-space mass (Isaac Lab's defaults 10 s^-2, zeta 1); an arm of six joints has none
  double nullspace_stiffness = 10.0;
  double nullspace_damping_ratio = 1.0;
  // damping of Lambda near a singularity, as task_control's dls_* damp J: the eigenvalues s^2
  // of J Mq^-1 J^T below dls_threshold^2 get l^2 = (1 - s^2 / eps^2) dls_damping^2 added
  double dls_threshold = 0.01;
  double dls_damping = 0.05;

  template <class V>
  void Visit(V& v) {
    v.Field("motion_stiffness_task", motion_stiffness_task,
            "motion stiffness per unit task mass, axes of {I} (1/s^2 x3, 1/s^2 x3)",
            Check::Range(0.0, 1e5));
    v.Field("motion_damping_ratio_task", motion_damping_ratio_task,
            "damping ratio of the motion control per axis (-)", Check::Range(0.0, 100.0));
    v.Field("contact_wrench_stiffness_task", contact_wrench_stiffness_task,
            "proportional gain of the force control (-)", Check::Range(0.0, 100.0));
    v.Field("contact_wrench_integral_task", contact_wrench_integral_task,
            "integral gain of the force control (1/s)", Check::Range(0.0, 1e3));
    v.Field("contact_damping_task", contact_damping_task,
            "velocity damping of the force-controlled axes per unit task mass (1/s)",
            Check::Range(0.0, 1e3));
    v.Field("contact_integral_limit", contact_integral_limit,
            "bound on the force control's integral term (N; N m)", Check::Range(0.0, 1e4));
    v.Field("nullspace_stiffness", nullspace_stiffness,
            "posture stiffness of a redundant arm's null space per unit joint mass (1/s^2)",
            Check::Range(0.0, 1e5));
    v.Field("nullspace_damping_ratio", nullspace_damping_ratio,
            "damping ratio of the null-space posture control (-)", Check::Range(0.0, 100.0));
    v.Field("dls_threshold", dls_threshold,
            "singular value of J Mq^-1/2 below which Lambda is damped (-)", Check::Range(0.0, 1.0));
    v.Field("dls_damping", dls_damping, "damping of Lambda at a singularity (-)",
            Check::Range(0.0, 1.0));
  }
};

}  // namespace mmbench
