#include "config/safe_name.h"

namespace mmbench {
namespace {

bool SafeChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '-';
}

}  // namespace

bool IsSafeName(const std::string& name) {
  if (name.empty() || name.size() > kMaxSafeNameLength || name[0] == '.') return false;
  for (char c : name) {
    if (!SafeChar(c)) return false;
  }
  return true;
}

std::string SafeName(const std::string& name) {
  std::string safe = name.substr(0, kMaxSafeNameLength);
  for (char& c : safe) {
    if (!SafeChar(c)) c = '_';
  }
  if (safe.empty()) return "_";
  if (safe[0] == '.') safe[0] = '_';
  return safe;
}

}  // namespace mmbench
