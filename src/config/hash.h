// A stable content hash: identities of sweeps, runs and resolved scenarios (not cryptographic).
#pragma once

#include <cstdint>
#include <string>

namespace mmbench {

// 64-bit FNV-1a of `text`.
std::uint64_t Fnv1a64(const std::string& text);

// `x` as 16 lower-case hex digits.
std::string Hex(std::uint64_t x);

}  // namespace mmbench
