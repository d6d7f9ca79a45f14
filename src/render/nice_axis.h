// Plot axes whose ticks read as round numbers: steps of 1, 2 or 5 times a power of ten.
#pragma once

#include <string>

namespace mmbench {

struct NiceAxis {
  double lo = 0.0, hi = 1.0;  // the range, multiples of step
  double step = 1.0;          // between ticks
  int intervals = 1;          // (hi - lo) / step
  std::string format;         // printf format of a tick's value: as many decimals as step needs
};

// The smallest range of multiples of a nice step that holds [lo, hi] in at most `most`
// intervals (at least 1); an empty or reversed range is taken as [lo, lo + 1].
NiceAxis MakeNiceAxis(double lo, double hi, int most);

// The smallest step of 1, 2 or 5 times a power of ten that is at least `at_least` (> 0).
double NiceStep(double at_least);

// The printf format of a value that is a multiple of `step`: as many decimals as `step` needs.
std::string NiceFormat(double step);

}  // namespace mmbench
