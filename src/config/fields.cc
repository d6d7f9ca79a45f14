#include "config/fields.h"

#include <cmath>
#include <sstream>

#include "config/problems.h"
#include "config/safe_name.h"

namespace mmbench {

std::string Check::Violation(double x) const {
  std::ostringstream msg;
  if (!std::isfinite(x)) return "must be a finite number";
  if (min_exclusive ? !(x > min) : !(x >= min)) {
    msg << "must be " << (min_exclusive ? "> " : ">= ") << min << ", got " << x;
  } else if (!(x <= max)) {
    msg << "must be <= " << max << ", got " << x;
  }
  return msg.str();
}

std::string Check::Violation(const std::string& s) const {
  if (safe_name && !IsSafeName(s)) {
    return "must be 1 to " + std::to_string(kMaxSafeNameLength) +
           " of the characters A-Z a-z 0-9 _ . - and not start with '.' (it names files), got '" +
           s + "'";
  }
  if (choices.empty()) return "";
  for (const std::string& c : choices) {
    if (c == s) return "";
  }
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  std::string msg = "unknown value '" + s + "' (allowed: " + list + ")";
  const std::string guess = ClosestMatch(s, choices);
  if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
  return msg;
}

}  // namespace mmbench
