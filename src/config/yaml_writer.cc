#include "config/yaml_writer.h"

#include <charconv>
#include <cmath>

namespace mmbench {

std::string FormatDouble(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, result.ptr);
}

std::string FormatMilli(double x) { return FormatDouble(std::round(x * 1e3) / 1e3); }

}  // namespace mmbench
