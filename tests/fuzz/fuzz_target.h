// The fuzz targets: libFuzzer's entry point, and what counts as a clean refusal of an input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include "config/problems.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace mmbench::fuzz {

inline std::string Text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A finding that is not a crash: reported, then aborted on (libFuzzer keeps the input).
[[noreturn]] inline void Fail(const std::string& what) {
  std::cerr << "fuzz finding: " << what << "\n";
  std::abort();
}

// Runs `load`; returns whether it accepted the input. An InputError is the clean refusal (each
// of its problems names where it came from); anything else thrown escapes and aborts.
template <class F>
bool Accepts(F&& load) {
  try {
    load();
    return true;
  } catch (const InputError& e) {
    if (e.problems().list().empty()) Fail("an InputError without problems");
    for (const Problem& p : e.problems().list()) {
      if (p.where.file.empty() || p.message.empty())
        Fail("a problem without file or message:\n" + e.problems().Format());
    }
    return false;
  }
}

}  // namespace mmbench::fuzz
