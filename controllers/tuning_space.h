// What `mmbench tune` may change of a controller, declared with the controller
// (ControllerRegistrar::AddController): each dimension one value of the search, written into a
// field of one of the controller's parameter sections (docs/tuning.md).
#pragma once

#include <string>
#include <vector>

namespace mmbench {

struct Tunable {
  std::string key;            // "section.field", e.g. "task_control.K_d"
  std::vector<int> elements;  // the array elements that all take the value; empty: a scalar
  double lo = 0.0, hi = 0.0;  // the search's bounds, in the field's unit
  bool log = true;            // searched in log(value) (bounds > 0), else linearly
  std::string help;           // what the dimension is, with its unit
};

using TuningSpace = std::vector<Tunable>;

}  // namespace mmbench
