#include "config/overrides.h"

#include "config/problems.h"

namespace mmbench {

std::set<std::string> ApplyOverrides(YAML::Node& root, const std::vector<std::string>& sets) {
  std::set<std::string> paths;
  for (const std::string& assignment : sets) {
    const Location where{"command line (--set " + assignment + ")", 0, 0};
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(where, "", "expected key.path=value");
    }
    const std::string path = assignment.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(assignment.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw InputError(where, path, "the value is not valid YAML: " + e.msg);
    }
    // walk the dotted path with node handles (yaml-cpp nodes are references, so reset() moves)
    std::vector<YAML::Node> chain{root};
    size_t start = 0;
    while (true) {
      const size_t dot = path.find('.', start);
      const std::string key = path.substr(start, dot - start);
      if (key.empty()) throw InputError(where, path, "empty key in the path");
      YAML::Node parent = chain.back();
      if (!parent.IsMap() && !parent.IsNull()) {
        throw InputError(where, path, "'" + key + "' is inside a value that is not a map");
      }
      if (dot == std::string::npos) {
        parent[key] = value;
        break;
      }
      if (!parent[key]) parent[key] = YAML::Node(YAML::NodeType::Map);
      chain.push_back(parent[key]);
      start = dot + 1;
    }
    paths.insert(path);
  }
  return paths;
}

}  // namespace mmbench
