#include "render/nice_axis.h"

#include <algorithm>
#include <cmath>

namespace mmbench {
namespace {

// a quotient within this of a whole number is that number (rounding of lo / step)
constexpr double kSlack = 1e-9;

}  // namespace

NiceAxis MakeNiceAxis(double lo, double hi, int most) {
  most = std::max(most, 1);
  if (!(hi > lo)) hi = lo + 1.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10((hi - lo) / most)));
  NiceAxis axis;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    axis.step = m * magnitude;
    axis.lo = std::floor(lo / axis.step + kSlack) * axis.step;
    axis.hi = std::ceil(hi / axis.step - kSlack) * axis.step;
    axis.intervals = static_cast<int>(std::lround((axis.hi - axis.lo) / axis.step));
    if (axis.intervals <= most) break;
  }
  axis.format = NiceFormat(axis.step);
  return axis;
}

double NiceStep(double at_least) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(at_least) + kSlack));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= at_least * (1.0 - kSlack)) return m * magnitude;
  }
  return 10.0 * magnitude;
}

std::string NiceFormat(double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + kSlack)));
  return "%." + std::to_string(decimals) + "f";
}

}  // namespace mmbench
