// One list of fields serves loading, saving and validation: each configuration struct has
//   template <class V> void Visit(V& v) { v.Field("key", member, "help (unit)", check); ... }
// and the visitors below (YamlReader, YamlWriter) walk it.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace mmbench {

// The admissible values of a field: a numeric interval (applied to each element of an array), a
// list of allowed strings, or a name safe as a file name (config/safe_name.h).
struct Check {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  std::vector<std::string> choices;
  bool safe_name = false;

  static Check AtLeast(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), false, {}};
  }
  static Check Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, {}}; }
  static Check Range(double lo, double hi) { return {lo, hi, false, {}}; }
  static Check OneOf(std::vector<std::string> allowed) {
    Check c;
    c.choices = std::move(allowed);
    return c;
  }
  static Check SafeName() {
    Check c;
    c.safe_name = true;
    return c;
  }

  // "" when `x` is admissible, else what is wrong with it
  std::string Violation(double x) const;
  std::string Violation(const std::string& s) const;
};

}  // namespace mmbench
