// Command-line overrides "--set key.path=value" applied to a parsed YAML document.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

namespace mmbench {

// Sets each "a.b.c=value" (value parsed as YAML) in `root`, creating intermediate maps.
// Returns the key paths set; a malformed assignment is an InputError naming it.
std::set<std::string> ApplyOverrides(YAML::Node& root, const std::vector<std::string>& sets);

}  // namespace mmbench
