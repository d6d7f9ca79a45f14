// The space `mmbench tune` searches: a controller's declared TuningSpace
// (controllers/tuning_space.h), its ranges as the command line may narrow or widen them, checked
// against a scenario; each point a vector in the unit cube, mapped to the fields' values.
#pragma once

#include <string>
#include <vector>

#include "controllers/tuning_space.h"
#include "scenario/scenario.h"

namespace mmbench {

// Significant digits of a tuned value: what the search evaluates is what tuned.yaml writes.
constexpr int kTunedDigits = 4;

struct Dimension {
  Tunable tunable;
  std::string name;        // "task_control.K_d[0,1,2]": the key and its elements
  double published = 0.0;  // the scenario's value (of the first element), clamped to the bounds
  double Value(double u) const;     // u in [0, 1] -> the value, rounded to kTunedDigits
  double Unit(double value) const;  // the inverse, unrounded
};

struct SearchSpace {
  std::string controller;
  std::vector<Dimension> dimensions;

  // The overrides "key[e]=value" that put the values of the point `u` in a scenario.
  std::vector<std::string> Overrides(const std::vector<double>& u) const;
  // The point of the published values.
  std::vector<double> Published() const;
  // The values of `u` as text, one per dimension (the trace's columns).
  std::vector<std::string> ValueTexts(const std::vector<double>& u) const;
};

// The space of `controller` on `scenario` (the first training scenario, loaded from `file`):
// its declared dimensions, each range in `ranges` ("NAME=LO:HI", NAME as Dimension::name)
// replacing that dimension's bounds; each bound loaded into the scenario as a check that the
// key exists and takes it. An InputError naming the option or the key otherwise.
SearchSpace MakeSearchSpace(const std::string& controller, const std::string& file,
                            const Scenario& scenario, const std::vector<std::string>& sets,
                            const std::vector<std::string>& ranges);

// The fragment (config/fragment.h) of `controller` with the values of `u`: each tuned field
// whole, its other elements as `scenario` has them, after the comment lines of `header`.
std::string TunedFragment(const SearchSpace& space, const std::vector<double>& u,
                          const Scenario& scenario, const std::string& header);

}  // namespace mmbench
