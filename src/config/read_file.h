// A whole file read into memory.
#pragma once

#include <optional>
#include <string>

namespace mmbench {

// The bytes of the file at `path`, or nothing when it cannot be opened or read.
std::optional<std::string> ReadFileText(const std::string& path);

}  // namespace mmbench
