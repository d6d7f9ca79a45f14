#include "scenario/provenance.h"

#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "config/hash.h"
#include "config/yaml_writer.h"
#include "version.h"

namespace mmbench {

std::string SoftwareLine() {
  return std::string("mmbench ") + MMBENCH_VERSION + " (git " + MMBENCH_GIT_COMMIT + "), MuJoCo " +
         mj_versionString();
}

namespace {

// "content <hash>" of a file, or its path when it cannot be read
std::string ContentName(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return path;
  std::ostringstream text;
  text << in.rdbuf();
  return "content " + Hex(Fnv1a64(text.str()));
}

}  // namespace

std::string ScenarioHash(const Scenario& scenario) {
  // the model files by their content, not where this checkout keeps them
  Scenario s = scenario;
  s.robot.scene = ContentName(s.robot.scene);
  s.robot.nominal_urdf = ContentName(s.robot.nominal_urdf);
  // the values alone: the YAML read back and written without its comments (units, help)
  return Hex(Fnv1a64(YAML::Dump(YAML::Load(ToYaml(s, "")))));
}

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
