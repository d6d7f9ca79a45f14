#include "scenario/provenance.h"

#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>

#include "config/hash.h"
#include "config/read_file.h"
#include "config/yaml_writer.h"
#include "controllers/registry.h"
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
  const std::optional<std::string> text = ReadFileText(path);
  return names[path] = text ? "content " + Hex(Fnv1a64(*text)) : path;
}

// `text` as YAML writes it alone: the text itself when it needs no quotes
bool WrittenPlain(const std::string& text) {
  YAML::Emitter e;
  e << text;
  return e.good() && text == e.c_str();
}

}  // namespace

// the scenario's values as YAML, without the comments of its file (units, help), and its dump
// cut where the controller and the seed go: cut[0] first cut[1] second cut[2]
struct ScenarioHashes::Values {
  std::mutex mutex;  // the full dump sets two of them
  YAML::Node yaml;
  std::array<std::string, 3> cut;
  bool has_cut = false, seed_first = false;

  std::string Dump(const std::string& controller, const std::string& seed) {
    const std::lock_guard<std::mutex> lock(mutex);
    yaml["control"]["controller"] = controller;
    yaml["seed"] = seed;
    return YAML::Dump(yaml);
  }
};

ScenarioHashes::ScenarioHashes(const Scenario& base) : values_(std::make_unique<Values>()) {
  // the model files by their content, not where this checkout keeps them
  Scenario s = base;
  s.robot.scene = ContentName(s.robot.scene);
  s.robot.nominal_urdf = ContentName(s.robot.nominal_urdf);
  values_->yaml = ToYamlNode(s);

  // a value that YAML writes plain takes the place of a plain marker, character for character
  const std::string controller_mark = "mmbench-controller-slot", seed_mark = "mmbench-seed-slot";
  const std::string dump = values_->Dump(controller_mark, seed_mark);
  const size_t c = dump.find(controller_mark), k = dump.find(seed_mark);
  if (c == std::string::npos || k == std::string::npos ||
      dump.find(controller_mark, c + 1) != std::string::npos ||
      dump.find(seed_mark, k + 1) != std::string::npos) {
    return;
  }
  values_->has_cut = true;
  values_->seed_first = k < c;
  const size_t first = std::min(c, k), second = std::max(c, k);
  const size_t first_end = first + (k < c ? seed_mark : controller_mark).size();
  const size_t second_end = second + (k < c ? controller_mark : seed_mark).size();
  values_->cut = {dump.substr(0, first), dump.substr(first_end, second - first_end),
                  dump.substr(second_end)};
}

ScenarioHashes::~ScenarioHashes() = default;

std::string ScenarioHashes::Of(const std::string& controller, std::uint64_t seed) const {
  if (!values_->has_cut || !WrittenPlain(controller)) return FullDumpOf(controller, seed);
  const std::string seed_text = std::to_string(seed);
  const std::array<std::string, 3>& cut = values_->cut;
  const bool seed_first = values_->seed_first;
  return Hex(Fnv1a64(cut[0] + (seed_first ? seed_text : controller) + cut[1] +
                     (seed_first ? controller : seed_text) + cut[2]));
}

std::string ScenarioHashes::FullDumpOf(const std::string& controller, std::uint64_t seed) const {
  return Hex(Fnv1a64(values_->Dump(controller, std::to_string(seed))));
}

std::string ScenarioHash(const Scenario& scenario) {
  return ScenarioHashes(scenario).Of(scenario.control.controller, scenario.seed);
}

nlohmann::json SoftwareJson() {
  nlohmann::json j = {
      {"mmbench", MMBENCH_VERSION}, {"git", MMBENCH_GIT_COMMIT}, {"mujoco", mj_versionString()}};
  for (const std::string& plugin : LoadedPlugins()) {
    j["plugins"].push_back({{"file", std::filesystem::path(plugin).filename().string()},
                            {"hash", ContentName(plugin)}});
  }
  return j;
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
