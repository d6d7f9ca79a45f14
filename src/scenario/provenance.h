// What produced an output: the mmbench version and git commit, the MuJoCo version, and the hash
// of the resolved scenario. Every metrics.json, resolved scenario, table and summary names them.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"

namespace mmbench {

// "mmbench 0.1.0 (git 1a2b3c4d5e6f), MuJoCo 2.2.2"
std::string SoftwareLine();

// 16 hex digits of the resolved scenario's values: its YAML without any comment (the wording of a
// key's help does not change it), the model files robot.scene and robot.nominal_urdf named by
// the hash of their content (the same in any checkout).
std::string ScenarioHash(const Scenario& scenario);

// The ScenarioHash of scenarios that differ from `base` only in their controller and seed (the
// runs of a grid point): `base` written and read back once, and its YAML dumped once with
// markers in the two places; each hash then fills them in (a controller name that YAML would
// quote takes a full dump). Threads may share it.
class ScenarioHashes {
 public:
  explicit ScenarioHashes(const Scenario& base);
  ~ScenarioHashes();

  std::string Of(const std::string& controller, std::uint64_t seed) const;
  // the same from a full dump of the YAML: what Of does for a name that YAML quotes
  std::string FullDumpOf(const std::string& controller, std::uint64_t seed) const;

 private:
  struct Values;
  std::unique_ptr<Values> values_;
};

// {"mmbench": version, "git": commit, "mujoco": version}, and "plugins": [{"file": its name,
// "hash": "content <hash>"}] when controller plug-ins are loaded
nlohmann::json SoftwareJson();

// SoftwareJson() with "scenario_hash".
nlohmann::json ProvenanceJson(const Scenario& scenario);
nlohmann::json ProvenanceJson(const std::string& scenario_hash);

}  // namespace mmbench
