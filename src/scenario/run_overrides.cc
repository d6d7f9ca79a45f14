#include "scenario/run_overrides.h"

namespace mmbench {

std::vector<std::string> RunOverrides(std::vector<std::string> sets,
                                      std::optional<std::uint64_t> seed,
                                      const std::string& controller) {
  if (seed) sets.push_back("seed=" + std::to_string(*seed));
  if (!controller.empty()) sets.push_back("control.controller=" + controller);
  return sets;
}

}  // namespace mmbench
