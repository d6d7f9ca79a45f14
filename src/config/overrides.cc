#include "config/overrides.h"

#include <cctype>
#include <optional>

#include "config/problems.h"

namespace mmbench {
namespace {

// one step of a key path: a key of a map, or an index into a list
struct Step {
  std::string key;  // "" for an index
  size_t index = 0;
};

// "a.b[2].c" -> a, b, [2], c; throws the message when malformed
std::vector<Step> ParsePath(const std::string& path) {
  std::vector<Step> steps;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot - start);
    const size_t bracket = part.find('[');
    const std::string key = part.substr(0, bracket);
    if (key.empty()) throw std::invalid_argument("empty key in the path");
    steps.push_back({key, 0});
    for (size_t i = bracket; i != std::string::npos;) {
      const size_t close = part.find(']', i);
      const std::string digits =
          close == std::string::npos ? "" : part.substr(i + 1, close - i - 1);
      bool ok = !digits.empty() && digits.size() <= 9;
      for (char c : digits) ok = ok && std::isdigit(static_cast<unsigned char>(c));
      if (!ok) throw std::invalid_argument("'" + part + "': an index is [0], [1], ...");
      steps.push_back({"", std::stoul(digits)});
      i = close + 1 == part.size() ? std::string::npos : close + 1;
      if (i != std::string::npos && part[i] != '[') {
        throw std::invalid_argument("'" + part + "': nothing may follow an index but another");
      }
    }
    if (dot == std::string::npos) return steps;
    start = dot + 1;
  }
}

std::string Text(const std::string& at, const Step& s) {
  if (!s.key.empty()) return at.empty() ? s.key : at + "." + s.key;
  return at + "[" + std::to_string(s.index) + "]";
}

// a copy of the node at `steps[0, n)` of `root`, or an invalid node
YAML::Node Find(const YAML::Node& root, const std::vector<Step>& steps, size_t n) {
  YAML::Node node = root;
  for (size_t i = 0; i < n; ++i) {
    const YAML::Node& at = node;  // const access: nothing is inserted
    const bool found = steps[i].key.empty() ? at.IsSequence() && steps[i].index < at.size()
                                            : at.IsMap() && at[steps[i].key];
    if (!found) return YAML::Node(YAML::NodeType::Undefined);
    node.reset(steps[i].key.empty() ? at[steps[i].index] : at[steps[i].key]);
  }
  return YAML::Clone(node);
}

}  // namespace

std::map<std::string, std::string> ApplyOverrides(YAML::Node& root,
                                                  const std::vector<std::string>& sets,
                                                  const std::function<YAML::Node()>& defaults) {
  std::map<std::string, std::string> assigned;
  std::optional<YAML::Node> default_root;  // asked for once, when the document lacks a list
  for (const std::string& assignment : sets) {
    const Location where{"command line (--set " + assignment + ")", 0, 0};
    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(where, "", "expected key.path=value");
    }
    const std::string path = assignment.substr(0, eq);
    std::vector<Step> steps;
    try {
      steps = ParsePath(path);
    } catch (const std::invalid_argument& e) {
      throw InputError(where, path, e.what());
    }
    YAML::Node value;
    try {
      value = YAML::Load(assignment.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw InputError(where, path, "the value is not valid YAML: " + e.msg);
    }
    // walk the path with node handles (yaml-cpp nodes are references: reset() moves the handle)
    YAML::Node node = root;
    std::string at;
    for (size_t i = 0; i < steps.size(); ++i) {
      const Step& s = steps[i];
      const bool last = i + 1 == steps.size();
      if (s.key.empty()) {
        if (!node.IsSequence()) throw InputError(where, path, "'" + at + "' is not a list");
        if (s.index >= node.size()) {
          throw InputError(where, path,
                           "index " + std::to_string(s.index) + " is out of range: '" + at +
                               "' has " + std::to_string(node.size()) +
                               (node.size() == 1 ? " element" : " elements"));
        }
        at = Text(at, s);
        if (last) {
          node[s.index] = value;
        } else {
          YAML::Node child = node[s.index];
          node.reset(child);
        }
        continue;
      }
      if (!node.IsMap() && !node.IsNull()) {
        throw InputError(where, path, "'" + s.key + "' is inside a value that is not a map");
      }
      at = Text(at, s);
      if (last) {
        node[s.key] = value;
        break;
      }
      if (!node[s.key]) {
        if (steps[i + 1].key.empty()) {  // a list to index: the default one
          if (!default_root) default_root = defaults();
          const YAML::Node list = Find(*default_root, steps, i + 1);
          if (!list || !list.IsSequence()) {
            throw InputError(where, path, "'" + at + "' is not a list of the scenario");
          }
          node[s.key] = list;
        } else {
          node[s.key] = YAML::Node(YAML::NodeType::Map);
        }
        assigned.emplace(at, assignment);
      }
      YAML::Node child = node[s.key];
      node.reset(child);
    }
    assigned[path] = assignment;
  }
  return assigned;
}

}  // namespace mmbench
