#include "scenario/provenance.h"

#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <mutex>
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

// "content <hash>" of a file, or its path when it cannot be read; read once per process (the
// model files of a batch's runs are read again by every run's hash otherwise)
std::string ContentName(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::string> names;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto known = names.find(path);
  if (known != names.end()) return known->second;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return names[path] = in ? "content " + Hex(Fnv1a64(text.str())) : path;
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
