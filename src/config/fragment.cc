#include "config/fragment.h"

#include <yaml-cpp/yaml.h>

#include "config/problems.h"
#include "config/yaml_reader.h"

namespace mmbench {
namespace {

// deeper than any scenario's maps: a section's list of maps, a map in it, and a field
constexpr int kMaxDepth = 8;

Location At(const std::string& file, const YAML::Node& node) {
  return {file, node.Mark().line + 1, node.Mark().column + 1};
}

void Flatten(const YAML::Node& map, const std::string& prefix, int depth, const std::string& file,
             std::vector<std::string>* out) {
  if (depth > kMaxDepth) {
    throw InputError(At(file, map), prefix, "maps nest deeper than a scenario's");
  }
  for (const auto& entry : map) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (key.empty() || key.find_first_of(".[]= ") != std::string::npos) {
      throw InputError(At(file, entry.first), path, "is no key of a scenario");
    }
    if (entry.second.IsMap()) {
      Flatten(entry.second, path, depth + 1, file, out);
      continue;
    }
    YAML::Emitter value;
    value << YAML::Flow << entry.second;
    out->push_back(path + "=" + value.c_str());
  }
}

}  // namespace

std::vector<std::string> FragmentOverrides(const std::string& path) {
  const YAML::Node root = ParseYaml(ReadInputFile(path, "scenario fragment"), path);
  std::vector<std::string> sets;
  Flatten(root, "", 1, path, &sets);
  return sets;
}

std::vector<std::string> WithFragments(const std::vector<std::string>& files,
                                       const std::vector<std::string>& sets) {
  std::vector<std::string> all;
  for (const std::string& file : files) {
    const std::vector<std::string> from = FragmentOverrides(file);
    all.insert(all.end(), from.begin(), from.end());
  }
  all.insert(all.end(), sets.begin(), sets.end());
  return all;
}

}  // namespace mmbench
