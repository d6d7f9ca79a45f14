#include "scenario/provenance.h"

#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include "config/hash.h"
#include "config/yaml_writer.h"
#include "version.h"

namespace mmbench {

std::string SoftwareLine() {
  return std::string("mmbench ") + MMBENCH_VERSION + " (git " + MMBENCH_GIT_COMMIT + "), MuJoCo " +
         mj_versionString();
}

std::string ScenarioHash(const Scenario& scenario) { return Hex(Fnv1a64(ToYaml(scenario, ""))); }

nlohmann::json SoftwareJson() {
  return {
      {"mmbench", MMBENCH_VERSION}, {"git", MMBENCH_GIT_COMMIT}, {"mujoco", mj_versionString()}};
}

nlohmann::json ProvenanceJson(const Scenario& scenario) {
  nlohmann::json j = SoftwareJson();
  j["scenario_hash"] = ScenarioHash(scenario);
  return j;
}

}  // namespace mmbench
