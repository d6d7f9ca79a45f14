// The parameters of the joint PD hold (controller joint_pd), section joint_pd of a scenario;
// the task-space controllers of a redundant arm hold its null space with the same gains.
#pragma once

#include <vector>

#include "config/fields.h"
#include "config/param_sections.h"

namespace mmbench {

constexpr const char* kJointPdSection = "joint_pd";

// The largest gains of the joint PD hold (N m/rad; N m s/rad).
constexpr double kMaxJointPdKp = 1e5, kMaxJointPdKd = 1e4;

// Joint-space PD about the initial configuration, with nominal gravity compensation.
struct JointPdConfig {
  std::vector<double> kp{2000.0, 2000.0, 1000.0, 200.0, 200.0, 100.0};  // N m/rad
  std::vector<double> kd{80.0, 80.0, 40.0, 8.0, 8.0, 4.0};              // N m s/rad

  template <class V>
  void Visit(V& v) {
    v.Field("kp", kp, "joint stiffness (N m/rad)", Check::Range(0.0, kMaxJointPdKp));
    v.Field("kd", kd, "joint damping (N m s/rad)", Check::Range(0.0, kMaxJointPdKd));
  }
};

// The section of a scenario's controller_sections.
inline JointPdConfig& JointPdOf(ParamSections& p) { return p.Get<JointPdConfig>(kJointPdSection); }
inline const JointPdConfig& JointPdOf(const ParamSections& p) {
  return p.Get<JointPdConfig>(kJointPdSection);
}

}  // namespace mmbench
