// Discrete-time linear filters built from continuous transfer functions, for the uncertainty-
// and-disturbance estimators of the controllers (G_f1, G_f2: docs/paper_facts.md#filters).
// A continuous transfer function
//   G(s) = num(s) / den(s)
// is discretized at the control period T, either by Tustin's rule s = (2/T) (z - 1)/(z + 1) or by
// an exact zero-order hold, into
//   y/u = (b0 + b1 z^-1 + ... + bn z^-n) / (1 + a1 z^-1 + ... + an z^-n),
// run in Direct Form II transposed. Construction validates and may throw; Step() and Reset() are
// the real-time path: noexcept, no allocation.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace mmbench {

// How a continuous transfer function becomes a discrete one.
enum class Discretization {
  kTustin,        // bilinear transform s = (2/T) (z - 1)/(z + 1), no prewarping
  kZeroOrderHold  // exact for an input held constant over each period
};

// Parses "tustin" or "zoh"; throws std::invalid_argument listing the allowed names otherwise.
Discretization ParseDiscretization(const std::string& name);

// A continuous transfer function num(s)/den(s), coefficients in descending powers of s.
struct ContinuousTf {
  std::vector<double> num;  // numerator; leading zeros are ignored
  std::vector<double> den;  // denominator; its leading coefficient must not be 0
};

// A single-input single-output discrete filter y/u = b(z^-1)/a(z^-1) with a[0] == 1, in Direct
// Form II transposed with n = deg a states:
//   y(k)   = b0 u(k) + s0
//   s_i   <- s_(i+1) + b_(i+1) u(k) - a_(i+1) y(k),   s_n = 0.
class DiscreteFilter {
 public:
  // The zero filter (b = [0], a = [1]): a placeholder until FromContinuous() replaces it.
  DiscreteFilter() = default;

  // Discretizes `tf` at the sample period `period` (s) with `method`. Throws
  // std::invalid_argument when num or den is empty or not finite, den's leading coefficient is 0,
  // tf is improper (deg num > deg den), period is not > 0, or tf is not stable: a pole with real
  // part >= 0 (poles within 1e-12 max(1, |p|) of the imaginary axis count as on it) is named in
  // the message.
  static DiscreteFilter FromContinuous(const ContinuousTf& tf, double period,
                                       Discretization method = Discretization::kTustin);

  // One sample: returns y(k) for the input u(k) and advances the state.
  double Step(double u) noexcept;

  // Sets the state to the steady state of the constant input u, so that Step(u) returns
  // DcGain() * u from the first call on.
  void Reset(double u = 0.0) noexcept;

  // Numerator coefficients b0..bn, in ascending powers of z^-1.
  const std::vector<double>& b() const { return b_; }

  // Denominator coefficients a0..an, in ascending powers of z^-1; a0 == 1.
  const std::vector<double>& a() const { return a_; }

  // The gain at z = 1: sum(b) / sum(a).
  double DcGain() const;

 private:
  DiscreteFilter(std::vector<double> b, std::vector<double> a);

  std::vector<double> b_{0.0};
  std::vector<double> a_{1.0};
  std::vector<double> state_;  // s_0..s_(n-1), sized once at construction
};

// The transfer function s G(s): num multiplied by s (used for the velocity-only UDE forms).
// Throws std::invalid_argument for the malformed tfs that FromContinuous() rejects (empty, not
// finite, den led by 0, improper) and when s G(s) would be improper.
ContinuousTf TimesS(const ContinuousTf& tf);

// The transfer function G(s / scale): every pole and zero times `scale` (> 0), so the bandwidth
// is `scale` times G's and the gain at DC is kept. Coefficient k of n (descending powers) is
// divided by scale^(n - k); num and den are each scaled by their own degree.
ContinuousTf FrequencyScaled(const ContinuousTf& tf, double scale);

// Six independent discrete filters, one for each task-space axis [v; w].
class FilterBank6 {
 public:
  // Six zero filters: a placeholder.
  FilterBank6() = default;

  // Discretizes tfs[i] for axis i, as DiscreteFilter::FromContinuous() does; the message of
  // the std::invalid_argument it throws starts with "axis i: ".
  FilterBank6(const std::array<ContinuousTf, 6>& tfs, double period, Discretization method);

  // One sample: y(k) for u(k), axis by axis.
  Eigen::Matrix<double, 6, 1> Step(const Eigen::Matrix<double, 6, 1>& u) noexcept;

  // Zeroes the state of every axis.
  void Reset() noexcept;

  // The filter of axis i, 0 <= i < 6; throws std::out_of_range otherwise.
  const DiscreteFilter& axis(int i) const { return filters_.at(static_cast<std::size_t>(i)); }

 private:
  std::array<DiscreteFilter, 6> filters_;
};

}  // namespace mmbench
