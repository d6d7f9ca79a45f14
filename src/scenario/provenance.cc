#include "scenario/provenance.h"

#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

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

// the bytes that tell a value from another of its type
template <class T>
std::string_view Bytes(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return {reinterpret_cast<const char*>(&x), sizeof x};
  } else if constexpr (std::is_same_v<T, std::string>) {
    return x;
  } else {  // a list of doubles
    return x.size() ? std::string_view(reinterpret_cast<const char*>(&*x.begin()),
                                       x.size() * sizeof(double))
                    : std::string_view();
  }
}

// A value's text where YAML writes it plain in any place, a block or a flow: none for a list, or
// for a text with a character that could need quotes.
template <class T>
std::optional<std::string> PlainText(const T& x) {
  std::string text;
  if constexpr (std::is_arithmetic_v<T>) {
    text = ScalarText(x);
  } else if constexpr (std::is_same_v<T, std::string>) {
    text = x;
  } else {
    return std::nullopt;
  }
  const auto safe = [](char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '.' ||
           c == '_' || c == '+' || c == '-';
  };
  if (text.empty() || !std::all_of(text.begin(), text.end(), safe) || !WrittenPlain(text))
    return std::nullopt;
  return text;
}

// One value of a struct in the order of its fields; a section's opening and closing count too.
struct Leaf {
  std::string path;  // "wall.stiffness"
  std::string key;   // "stiffness"
  std::string bytes;
  int slot = -1;  // the marker that its text replaces in a dump, if any
};

// Walks a struct's values: records them with their key paths, or compares them with a recording
// and gives, in place of comparing them, the plain text of those with a slot.
class Leaves {
 public:
  Leaves() = default;  // records
  Leaves(const std::vector<Leaf>* recorded, std::vector<std::string>* texts)
      : recorded_(recorded), texts_(texts) {}

  template <class T>
  void Field(const char* key, const T& value, const char*, const Check& = {}) {
    Value(key, Bytes(value), [&] { return PlainText(value); });
  }
  template <class S>
  void Section(const char* key, S& section, const char*) {
    Value(key, "{");
    const size_t outer = prefix_.size();
    if (!recorded_) prefix_ += std::string(key) + '.';
    section.Visit(*this);
    prefix_.resize(outer);
    Value(key, "}");
  }
  template <class S, size_t N>
  void SectionArray(const char* key, std::array<S, N>& sections, const char* help) {
    SectionSpan(key, sections.data(), N, help);
  }
  template <class S>
  void SectionSpan(const char* key, S* sections, size_t n, const char*) {
    Value(key, "[" + std::to_string(n));
    const size_t outer = prefix_.size();
    for (size_t i = 0; i < n; ++i) {
      if (!recorded_)
        prefix_.replace(outer, std::string::npos, key + ("[" + std::to_string(i)) + "].");
      sections[i].Visit(*this);
    }
    prefix_.resize(outer);
    Value(key, "]");
  }

  // a comparison's outcome: every value but the slots' the same, every slot's text plain
  bool same() const { return same_ && next_ == recorded_->size(); }
  std::vector<Leaf> recording;

 private:
  void Value(const char* key, std::string_view bytes) {
    Value(key, bytes, [] { return std::optional<std::string>(); });
  }
  template <class Text>
  void Value(const char* key, std::string_view bytes, const Text& text) {
    if (!recorded_) {
      recording.push_back({prefix_ + key, key, std::string(bytes)});
      return;
    }
    if (!same_ || next_ == recorded_->size()) {
      same_ = false;
      return;
    }
    const Leaf& leaf = (*recorded_)[next_++];
    if (leaf.key != key) {
      same_ = false;
    } else if (leaf.slot < 0) {
      same_ = leaf.bytes == bytes;
    } else if (std::optional<std::string> t = text()) {
      (*texts_)[leaf.slot] = std::move(*t);
    } else {
      same_ = false;
    }
  }

  const std::vector<Leaf>* recorded_ = nullptr;
  std::vector<std::string>* texts_ = nullptr;
  std::string prefix_;
  size_t next_ = 0;
  bool same_ = true;
};

// the scenario with its model files named by their content, not where this checkout keeps them
Scenario ContentNamed(Scenario s) {
  s.robot.scene = ContentName(s.robot.scene);
  s.robot.nominal_urdf = ContentName(s.robot.nominal_urdf);
  return s;
}

// the hash of a scenario whose model files are named by their content already
std::string HashOfNamed(const Scenario& named) {
  return Hex(Fnv1a64(YAML::Dump(ToYamlNode(named))));
}

}  // namespace

std::string ScenarioHash(const Scenario& scenario) { return HashOfNamed(ContentNamed(scenario)); }

// base's values (its model files named by content, as in its dump), and its dump cut at the
// markers: head, then each slot's text and what follows it
struct ScenarioHashes::Template {
  std::vector<Leaf> leaves;
  size_t slots = 0;
  bool cut = false;  // else every hash takes a full dump
  std::string head;
  std::vector<std::pair<int, std::string>> tail;
};

ScenarioHashes::ScenarioHashes(const Scenario& base, const std::vector<std::string>& keys)
    : template_(std::make_unique<Template>()) {
  Template& t = *template_;
  Scenario named = ContentNamed(base);
  Leaves record;
  named.Visit(record);
  t.leaves = std::move(record.recording);
  t.slots = keys.size();

  // a marker in the place of each key's value in the tree (a scalar, reached by its key path)
  const auto marker = [](int slot) { return "mmbench-slot-" + std::to_string(slot) + "-mark"; };
  YAML::Node yaml = ToYamlNode(named);
  std::vector<std::pair<size_t, int>> marks;  // where in the dump, which slot
  for (size_t k = 0; k < keys.size(); ++k) {
    const auto leaf = std::find_if(t.leaves.begin(), t.leaves.end(),
                                   [&](const Leaf& l) { return l.path == keys[k]; });
    if (leaf == t.leaves.end() || keys[k].find('[') != std::string::npos) continue;
    YAML::Node node = yaml;
    for (size_t from = 0; from <= keys[k].size();) {
      const size_t dot = std::min(keys[k].find('.', from), keys[k].size());
      node.reset(node[keys[k].substr(from, dot - from)]);
      from = dot + 1;
    }
    if (!node.IsScalar()) continue;
    leaf->slot = static_cast<int>(k);
    node = marker(leaf->slot);
    marks.emplace_back(0, leaf->slot);
  }
  const std::string dump = YAML::Dump(yaml);
  for (auto& [at, slot] : marks) {
    at = dump.find(marker(slot));
    if (at == std::string::npos || dump.find(marker(slot), at + 1) != std::string::npos) {
      return;
    }
  }
  std::sort(marks.begin(), marks.end());
  t.head = dump.substr(0, marks.empty() ? dump.size() : marks.front().first);
  for (size_t m = 0; m < marks.size(); ++m) {
    const size_t from = marks[m].first + marker(marks[m].second).size();
    const size_t to = m + 1 < marks.size() ? marks[m + 1].first : dump.size();
    t.tail.emplace_back(marks[m].second, dump.substr(from, to - from));
  }
  t.cut = true;
}

ScenarioHashes::~ScenarioHashes() = default;

std::string ScenarioHashes::Of(Scenario scenario) const {
  const Template& t = *template_;
  Scenario named = ContentNamed(std::move(scenario));
  if (!t.cut) return HashOfNamed(named);
  std::vector<std::string> texts(t.slots);
  Leaves compare(&t.leaves, &texts);
  named.Visit(compare);
  if (!compare.same()) return HashOfNamed(named);
  std::string dump = t.head;
  for (const auto& [slot, text] : t.tail) {
    dump += texts[slot];
    dump += text;
  }
  return Hex(Fnv1a64(dump));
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
