// Names read from inputs that become parts of file paths: a scenario's name (checked, see
// Check::SafeName), a URDF's link and robot names (sanitised: they are someone else's files).
#pragma once

#include <string>

namespace mmbench {

// The longest safe name: room for suffixes within a file system's 255 bytes.
constexpr size_t kMaxSafeNameLength = 100;

// Whether `name` can be one component of a path as it is: 1 to kMaxSafeNameLength characters
// of A-Z a-z 0-9 _ . -, not starting with '.' (so neither "..", nor hidden, nor a folder).
bool IsSafeName(const std::string& name);

// `name` made safe: every other character becomes '_', as does a leading '.'; "" becomes "_";
// cut to kMaxSafeNameLength. Distinct names may give the same result.
std::string SafeName(const std::string& name);

}  // namespace mmbench
