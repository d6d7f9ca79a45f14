// What produced an output: the mmbench version and git commit, the MuJoCo version, and the hash
// of the resolved scenario. Every metrics.json, resolved scenario, table and summary names them.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace mmbench {

// "mmbench 0.1.0 (git 1a2b3c4d5e6f), MuJoCo 2.2.2"
std::string SoftwareLine();

// 16 hex digits of the resolved scenario's values: its YAML without any comment (the wording of a
// key's help does not change it), the model files robot.scene and robot.nominal_urdf named by
// the hash of their content (the same in any checkout).
std::string ScenarioHash(const Scenario& scenario);

// The ScenarioHash of scenarios that differ from `base` only in the values of `keys` (the runs
// of a sweep: their controller, seed and axis values). `base`'s YAML is dumped once with a marker
// in place of each of those values; a hash compares a scenario's values with `base`'s and fills
// its own into the markers. One that differs elsewhere, or whose value YAML would not write plain
// there (a list, a string that needs quotes), takes a full dump. Threads may share it.
class ScenarioHashes {
 public:
  ScenarioHashes(const Scenario& base, const std::vector<std::string>& keys);
  ~ScenarioHashes();

  std::string Of(Scenario scenario) const;

 private:
  struct Template;
  std::unique_ptr<Template> template_;
};

// {"mmbench": version, "git": commit, "mujoco": version}, and "plugins": [{"file": its name,
// "hash": "content <hash>"}] when controller plug-ins are loaded
nlohmann::json SoftwareJson();

// SoftwareJson() with "scenario_hash".
nlohmann::json ProvenanceJson(const Scenario& scenario);
nlohmann::json ProvenanceJson(const std::string& scenario_hash);

}  // namespace mmbench
