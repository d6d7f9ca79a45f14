// Fuzz target: the "--set key=value" overrides (ApplyOverrides) on a scenario. The input's lines
// that begin with "--set " are the assignments, the other lines the base scenario's text.
#include <sstream>
#include <vector>

#include "config/overrides.h"
#include "config/yaml_reader.h"
#include "config/yaml_writer.h"
#include "fuzz/fuzz_target.h"
#include "scenario/load.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mmbench;
  std::istringstream in(fuzz::Text(data, size));
  std::string line, text;
  std::vector<std::string> sets;
  while (std::getline(in, line)) {
    if (line.rfind("--set ", 0) == 0) {
      sets.push_back(line.substr(6));
    } else {
      text += line + "\n";
    }
  }
  // the overrides alone, on the parsed text: every assignment's key path is reported set
  fuzz::Accepts([&] {
    YAML::Node root = ParseYaml(text, "fuzz.yaml");
    const auto paths =
        ApplyOverrides(root, sets, [] { return YAML::Load(ToYaml(Scenario{}, "defaults")); });
    for (const std::string& s : sets)
      if (!paths.count(s.substr(0, s.find('=')))) fuzz::Fail("--set " + s + " is not reported set");
  });
  // and through the scenario loader, which validates the result
  fuzz::Accepts([&] {
    LoadScenarioText(text, "fuzz.yaml", std::string(MMBENCH_SOURCE_DIR) + "/scenarios", sets);
  });
  return 0;
}
