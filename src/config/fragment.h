// A scenario fragment: a YAML file of some of a scenario's keys (a tuned controller's sections,
// `mmbench tune`'s tuned.yaml), applied over a scenario as the --set overrides its values make.
#pragma once

#include <string>
#include <vector>

namespace mmbench {

// The overrides "a.b.c=value" of every value of the fragment `path` that is no map, in the
// file's order, each value written as YAML. An InputError naming the file, line and key when it
// is no YAML map, a key could not be a key path's step, or its maps nest deeper than a
// scenario's.
std::vector<std::string> FragmentOverrides(const std::string& path);

// The overrides of each fragment of `files` in turn, then `sets` (which win over them).
std::vector<std::string> WithFragments(const std::vector<std::string>& files,
                                       const std::vector<std::string>& sets);

}  // namespace mmbench
