#include "config/yaml_writer.h"

#include <charconv>

namespace mmbench {

std::string FormatDouble(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, result.ptr);
}

}  // namespace mmbench
