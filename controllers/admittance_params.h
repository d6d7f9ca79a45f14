// The parameters of the admittance controller (controller admittance), section admittance of a
// scenario: the mass-spring-damper of ros2_controllers' admittance_controller, per task axis in
// {I}, and its F/T filter (docs/controllers.md#admittance-control: every default's rule).
#pragma once

#include <array>

#include "config/fields.h"
#include "config/param_sections.h"

namespace mmbench {

constexpr const char* kAdmittanceSection = "admittance";

struct AdmittanceConfig {
  // the spring the paper gives its impedance (N/m x3, N m/rad x3)
  std::array<double, 6> stiffness{200.0, 200.0, 200.0, 20.0, 20.0, 20.0};
  // the spring's natural frequency at 5 rad/s: mass = stiffness / 25 (kg x3, kg m^2 x3)
  std::array<double, 6> mass{8.0, 8.0, 8.0, 0.8, 0.8, 0.8};
  // critically damped: damping = damping_ratio 2 sqrt(mass stiffness) (-)
  std::array<double, 6> damping_ratio{1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  // weight of the measured wrench on each free axis: 1 selects it, 0 leaves the axis to the
  // reference alone (-)
  std::array<double, 6> selected_axes{1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  // damping on a force-controlled axis, where the spring is off: the force loop on the paper's
  // wall (1000 N/m) critically damped, 2 sqrt(1000 N/m x 8 kg); a torque loop as the free
  // rotations, 2 sqrt(20 N m/rad x 0.8 kg m^2) (N s/m x3, N m s/rad x3)
  std::array<double, 6> force_damping{180.0, 180.0, 180.0, 8.0, 8.0, 8.0};
  // exponential smoothing of the wrench, w <- a w_measured + (1 - a) w: a 10 Hz corner at the
  // 8 ms control period, a = 1 - exp(-2 pi 10 Hz 8 ms) (-)
  double ft_filter_coefficient = 0.4;
  double dls_threshold = 0.01;  // smallest singular value of J where damping starts (-)
  double dls_damping = 0.05;    // damping at a singular J (-)

  template <class V>
  void Visit(V& v) {
    v.Field("stiffness", stiffness, "admittance spring per axis (N/m x3, N m/rad x3)",
            Check::Range(0.0, 1e6));
    v.Field("mass", mass, "admittance mass per axis (kg x3, kg m^2 x3)", Check::Range(1e-3, 1e4));
    v.Field("damping_ratio", damping_ratio,
            "damping = damping_ratio 2 sqrt(mass stiffness) on a free axis (-)",
            Check::Range(0.0, 100.0));
    v.Field("selected_axes", selected_axes,
            "weight of the measured wrench on each free axis: 1 selects, 0 ignores (-)",
            Check::Range(0.0, 1.0));
    v.Field("force_damping", force_damping,
            "damping on a force-controlled axis (N s/m x3, N m s/rad x3)", Check::Range(1e-3, 1e5));
    v.Field("ft_filter_coefficient", ft_filter_coefficient,
            "exponential smoothing of the wrench: 1 = no filter (-)", Check{0.0, 1.0, true, {}});
    v.Field("dls_threshold", dls_threshold,
            "singular value of J below which damped least squares starts (-)",
            Check::Range(0.0, 1.0));
    v.Field("dls_damping", dls_damping, "damping of the least squares at a singularity (-)",
            Check::Range(0.0, 1.0));
  }
};

}  // namespace mmbench
