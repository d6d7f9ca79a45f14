#include "tune/search_space.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "config/problems.h"
#include "config/yaml_writer.h"
#include "controllers/registry.h"
#include "scenario/load.h"

namespace mmbench {
namespace {

std::string NameOf(const Tunable& t) {
  if (t.elements.empty()) return t.key;
  std::string name = t.key + "[";
  for (size_t i = 0; i < t.elements.size(); ++i) {
    name += (i ? "," : "") + std::to_string(t.elements[i]);
  }
  return name + "]";
}

// the overrides that give every element of `d` the value `x`
void AddOverrides(const Dimension& d, double x, std::vector<std::string>* sets) {
  const std::string text = FormatDouble(x);
  if (d.tunable.elements.empty()) sets->push_back(d.tunable.key + "=" + text);
  for (int e : d.tunable.elements) {
    sets->push_back(d.tunable.key + "[" + std::to_string(e) + "]=" + text);
  }
}

// the node at the key path "a.b.c" of the scenario's resolved YAML, or a null node
YAML::Node Field(const YAML::Node& root, const std::string& key) {
  YAML::Node node = YAML::Clone(root);
  size_t start = 0;
  while (true) {
    const size_t dot = key.find('.', start);
    if (!node.IsMap()) return YAML::Node();
    node = node[key.substr(start, dot - start)];
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
}

// the number "LO" or "HI" of a range, or why not
bool ParseBound(const std::string& text, double* x) {
  char* end = nullptr;
  *x = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(*x);
}

void ApplyRange(const std::string& range, std::vector<Dimension>* dims) {
  const Location where{"command line (--range " + range + ")", 0, 0};
  const size_t eq = range.rfind('=');
  const std::string name = range.substr(0, eq);
  auto d =
      std::find_if(dims->begin(), dims->end(), [&](const Dimension& x) { return x.name == name; });
  if (d == dims->end()) {
    std::string names;
    for (const Dimension& x : *dims) names += (names.empty() ? "" : ", ") + x.name;
    throw InputError(where, "", "no dimension '" + name + "'; the dimensions are " + names);
  }
  const std::string bounds = eq == std::string::npos ? "" : range.substr(eq + 1);
  const size_t colon = bounds.find(':');
  Tunable t = d->tunable;
  if (colon == std::string::npos || !ParseBound(bounds.substr(0, colon), &t.lo) ||
      !ParseBound(bounds.substr(colon + 1), &t.hi)) {
    throw InputError(where, "", "a range is NAME=LO:HI with finite numbers");
  }
  const std::string problem = TunableProblem(t);
  if (!problem.empty()) throw InputError(where, "", problem);
  d->tunable = t;
}

}  // namespace

double Dimension::Value(double u) const {
  const Tunable& t = tunable;
  u = std::clamp(u, 0.0, 1.0);
  const double x = t.log ? std::exp(std::log(t.lo) + u * (std::log(t.hi) - std::log(t.lo)))
                         : t.lo + u * (t.hi - t.lo);
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", kTunedDigits, x);
  return std::clamp(std::strtod(text, nullptr), t.lo, t.hi);
}

double Dimension::Unit(double value) const {
  const Tunable& t = tunable;
  const double u = t.log ? (std::log(value) - std::log(t.lo)) / (std::log(t.hi) - std::log(t.lo))
                         : (value - t.lo) / (t.hi - t.lo);
  return std::clamp(u, 0.0, 1.0);
}

std::vector<std::string> SearchSpace::Overrides(const std::vector<double>& u) const {
  std::vector<std::string> sets;
  for (size_t i = 0; i < dimensions.size(); ++i)
    AddOverrides(dimensions[i], dimensions[i].Value(u[i]), &sets);
  return sets;
}

std::vector<double> SearchSpace::Published() const {
  std::vector<double> u;
  for (const Dimension& d : dimensions) u.push_back(d.Unit(d.published));
  return u;
}

std::vector<std::string> SearchSpace::ValueTexts(const std::vector<double>& u) const {
  std::vector<std::string> texts;
  for (size_t i = 0; i < dimensions.size(); ++i) {
    texts.push_back(FormatDouble(dimensions[i].Value(u[i])));
  }
  return texts;
}

SearchSpace MakeSearchSpace(const std::string& controller, const std::string& file,
                            const Scenario& scenario, const std::vector<std::string>& sets,
                            const std::vector<std::string>& ranges) {
  SearchSpace space{controller, {}};
  const TuningSpace declared = TuningSpaceOf(controller);
  if (declared.empty()) {
    throw InputError({"command line", 0, 0}, "",
                     "controller '" + controller + "' declares nothing to tune");
  }
  for (const Tunable& t : declared) space.dimensions.push_back({t, NameOf(t), 0.0});
  for (const std::string& range : ranges) ApplyRange(range, &space.dimensions);

  const YAML::Node resolved = YAML::Load(ResolvedYaml(scenario));
  for (Dimension& d : space.dimensions) {
    const YAML::Node field = Field(resolved, d.tunable.key);
    const YAML::Node value =
        d.tunable.elements.empty()
            ? field
            : (field.IsSequence() && static_cast<size_t>(d.tunable.elements[0]) < field.size()
                   ? field[d.tunable.elements[0]]
                   : YAML::Node());
    double published = 0.0;
    if (!value.IsScalar() || !ParseBound(value.Scalar(), &published)) {
      throw InputError({file, 0, 0}, d.name,
                       "controller '" + controller +
                           "' tunes it, but the scenario has no such "
                           "number");
    }
    d.published = std::clamp(published, d.tunable.lo, d.tunable.hi);
    // each bound must load: the key exists and its field takes the value
    for (const double bound : {d.tunable.lo, d.tunable.hi}) {
      std::vector<std::string> with = sets;
      AddOverrides(d, bound, &with);
      try {
        LoadScenario(file, with);
      } catch (const InputError& e) {
        throw InputError({"command line (--range " + d.name + ")", 0, 0}, "",
                         "its bound " + FormatDouble(bound) + " does not load: " + e.what());
      }
    }
  }
  return space;
}

std::string TunedFragment(const SearchSpace& space, const std::vector<double>& u,
                          const Scenario& scenario, const std::string& header) {
  const YAML::Node resolved = YAML::Load(ResolvedYaml(scenario));
  YAML::Node root;
  root["control"]["controller"] = space.controller;
  for (size_t i = 0; i < space.dimensions.size(); ++i) {
    const Dimension& d = space.dimensions[i];
    const std::string text = FormatDouble(d.Value(u[i]));
    // the field as the scenario has it, its tuned elements replaced; the path's maps created
    YAML::Node field = Field(root, d.tunable.key);
    if (!field.IsDefined() || field.IsNull()) field = Field(resolved, d.tunable.key);
    if (d.tunable.elements.empty()) {
      field = YAML::Node(text);
    } else {
      for (int e : d.tunable.elements) field[e] = text;
    }
    YAML::Node at = root;
    const std::string& key = d.tunable.key;
    size_t start = 0;
    for (size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
      at.reset(at[key.substr(start, dot - start)]);
      start = dot + 1;
    }
    at[key.substr(start)] = field;
  }
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out << root;
  std::string text;
  size_t start = 0;
  while (start < header.size()) {
    const size_t nl = header.find('\n', start);
    text += "# " + header.substr(start, nl - start) + "\n";
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  return text + out.c_str() + "\n";
}

}  // namespace mmbench
