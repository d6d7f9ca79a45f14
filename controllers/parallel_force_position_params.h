// The parameters of the parallel force/position controller (controller parallel_fp), section
// parallel_fp of a scenario (Chiaverini and Sciavicco 1993; docs/controllers.md#parallel-
// forceposition-control: every default's rule).
#pragma once

#include <array>

#include "config/fields.h"
#include "config/param_sections.h"

namespace mmbench {

constexpr const char* kParallelFpSection = "parallel_fp";

struct ParallelFpConfig {
  // the position part: the paper's stiffness (N/m x3, N m/rad x3)
  std::array<double, 6> K_P{200.0, 200.0, 200.0, 20.0, 20.0, 20.0};
  // critically damped at the arm's task-space inertia at the start pose, 2 sqrt(K_P m): m =
  // 7.5 kg (M0's translational diagonal 7.3-7.9 kg), 0.2 kg m^2 (its rotational one 0-0.5)
  // (N s/m x3, N m s/rad x3)
  std::array<double, 6> D{80.0, 80.0, 80.0, 4.0, 4.0, 4.0};
  // the force PI on the force-controlled axes: the proportional gain the paper's K_f (-) and
  // the integral gain K_I = K_F w_i, its zero w_i a decade below the force loop's natural
  // frequency on the paper's wall (1/s)
  double K_F = 5.0;
  double K_I = 13.0;
  double dls_threshold = 0.01;  // smallest singular value of J where damping starts (-)
  double dls_damping = 0.05;    // damping at a singular J (-)

  template <class V>
  void Visit(V& v) {
    v.Field("K_P", K_P, "position stiffness (N/m x3, N m/rad x3)", Check::Range(0.0, 1e6));
    v.Field("D", D, "position damping (N s/m x3, N m s/rad x3)", Check::Range(0.0, 1e5));
    v.Field("K_F", K_F, "proportional gain of the force PI (-)", Check::Range(0.0, 1e3));
    v.Field("K_I", K_I, "integral gain of the force PI (1/s)", Check::Range(0.0, 1e4));
    v.Field("dls_threshold", dls_threshold,
            "singular value of J below which damped least squares starts (-)",
            Check::Range(0.0, 1.0));
    v.Field("dls_damping", dls_damping, "damping of the least squares at a singularity (-)",
            Check::Range(0.0, 1.0));
  }
};

}  // namespace mmbench
