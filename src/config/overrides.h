// Command-line overrides "--set key.path=value" applied to a parsed YAML document.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mmbench {

// Sets each "a.b.c=value" (value parsed as YAML) in `root`, creating intermediate maps. A step
// "key[i]" is element i of a list: of the document's, or else a copy of the list in `defaults()`
// (every default value as a document, asked for only then); elements of lists of maps too:
// "a.list[0].b=value". Returns every key path set or created -> its assignment; a malformed
// assignment or an index out of range is an InputError naming it.
std::map<std::string, std::string> ApplyOverrides(YAML::Node& root,
                                                  const std::vector<std::string>& sets,
                                                  const std::function<YAML::Node()>& defaults);

}  // namespace mmbench
