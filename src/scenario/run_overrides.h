// The overrides of one run as `mmbench run` takes them: --set key=value, then --seed and
// --controller, which win over the scenario file and over --set.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mmbench {

// `sets`, then "seed=N" when `seed` is given and "control.controller=ID" when `controller` is
// not empty.
std::vector<std::string> RunOverrides(std::vector<std::string> sets,
                                      std::optional<std::uint64_t> seed,
                                      const std::string& controller);

}  // namespace mmbench
