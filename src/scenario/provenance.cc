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

// the scenario's values as YAML, without the comments of its file (units, help)
struct ScenarioHashes::Values {
  std::mutex mutex;  // Of() sets two of them
  YAML::Node yaml;
};

ScenarioHashes::ScenarioHashes(const Scenario& base) : values_(std::make_unique<Values>()) {
  // the model files by their content, not where this checkout keeps them
  Scenario s = base;
  s.robot.scene = ContentName(s.robot.scene);
  s.robot.nominal_urdf = ContentName(s.robot.nominal_urdf);
  values_->yaml = YAML::Load(ToYaml(s, ""));
}

ScenarioHashes::~ScenarioHashes() = default;

std::string ScenarioHashes::Of(const std::string& controller, std::uint64_t seed) const {
  const std::lock_guard<std::mutex> lock(values_->mutex);
  values_->yaml["control"]["controller"] = controller;
  values_->yaml["seed"] = std::to_string(seed);
  return Hex(Fnv1a64(YAML::Dump(values_->yaml)));
}

std::string ScenarioHash(const Scenario& scenario) {
  return ScenarioHashes(scenario).Of(scenario.control.controller, scenario.seed);
}

nlohmann::json SoftwareJson() {
  return {
      {"mmbench", MMBENCH_VERSION}, {"git", MMBENCH_GIT_COMMIT}, {"mujoco", mj_versionString()}};
}

nlohmann::json ProvenanceJson(const Scenario& scenario) {
  return ProvenanceJson(ScenarioHash(scenario));
}

nlohmann::json ProvenanceJson(const std::string& scenario_hash) {
  nlohmann::json j = SoftwareJson();
  j["scenario_hash"] = scenario_hash;
  return j;
}

}  // namespace mmbench
