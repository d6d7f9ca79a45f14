// The task-space reference over time (scenario section task): the wall-wiping timeline.
#pragma once

#include <Eigen/Geometry>

#include "controllers/controller.h"
#include "scenario/scenario.h"

namespace mmbench {

// Anything that gives the controllers their task-space reference over time.
class ReferenceSource {
 public:
  virtual ~ReferenceSource() = default;
  // The reference at time t (s): pose, twist, acceleration, desired force and K_f.
  virtual void At(double t, TaskReference& out) const = 0;
};

// The scenario's timeline.
class TaskReferenceGenerator final : public ReferenceSource {
 public:
  // `X_IT0`: the tool's start pose in {I}; `y_contact`: the tool centre's y when its surface is
  // at the wall face plus task.contact_depth.
  TaskReferenceGenerator(const TaskConfig& task, const BaseMotionConfig& base,
                         const Eigen::Isometry3d& X_IT0, double y_contact);

  void At(double t, TaskReference& out) const override;

 private:
  TaskConfig task_;
  BaseMotionConfig base_;
  Eigen::Isometry3d X_IT0_;
  double y_contact_;
};

}  // namespace mmbench
