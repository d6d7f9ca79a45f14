// Fuzz target: scenario text -> validated scenario (LoadScenarioText). A scenario it accepts
// must write a resolved copy that loads again to the same resolved copy.
#include "fuzz/fuzz_target.h"
#include "scenario/load.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mmbench;
  const std::string dir = std::string(MMBENCH_SOURCE_DIR) + "/scenarios";
  Scenario scenario;
  if (!fuzz::Accepts(
          [&] { scenario = LoadScenarioText(fuzz::Text(data, size), "fuzz.yaml", dir); }))
    return 0;
  const std::string resolved = ResolvedYaml(scenario);
  Scenario again;
  if (!fuzz::Accepts([&] { again = LoadScenarioText(resolved, "resolved.yaml", dir); }))
    fuzz::Fail("the resolved copy of an accepted scenario is refused:\n" + resolved);
  if (ResolvedYaml(again) != resolved)
    fuzz::Fail("the resolved copy changes when reloaded:\n" + resolved);
  return 0;
}
