// Writes a configuration struct back as YAML, every field with its help text as a comment:
// the resolved scenario that a run leaves beside its results.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "config/fields.h"

namespace mmbench {

// Shortest text that reads back as exactly `x`.
std::string FormatDouble(double x);
// FormatDouble of `x` rounded to three decimals (a figure in mm, mrad or ms for a message).
std::string FormatMilli(double x);

// A scalar's text in the tree of YamlNodeWriter: FormatDouble, decimal integers, true or false.
inline std::string ScalarText(double x) { return FormatDouble(x); }
inline std::string ScalarText(int x) { return std::to_string(x); }
inline std::string ScalarText(std::uint64_t x) { return std::to_string(x); }
inline std::string ScalarText(bool x) { return x ? "true" : "false"; }

class YamlWriter {
 public:
  explicit YamlWriter(YAML::Emitter* out) : out_(out) {}

  template <class T>
  void Field(const char* key, const T& value, const char* help, const Check& = {}) {
    *out_ << YAML::Key << key << YAML::Value;
    Emit(value);
    if (!in_flow_) *out_ << YAML::Comment(help);
  }

  template <class S>
  void Section(const char* key, S& section, const char* help) {
    *out_ << YAML::Key << key << YAML::Comment(help) << YAML::Value << YAML::BeginMap;
    section.Visit(*this);
    *out_ << YAML::EndMap;
  }

  template <class S, size_t N>
  void SectionArray(const char* key, std::array<S, N>& sections, const char* help) {
    SectionSpan(key, sections.data(), N, help);
  }
  template <class S>
  void SectionSpan(const char* key, S* sections, size_t n, const char* help) {
    *out_ << YAML::Key << key << YAML::Comment(help) << YAML::Value << YAML::BeginSeq;
    in_flow_ = true;  // one line per section, without comments
    for (size_t i = 0; i < n; ++i) {
      *out_ << YAML::Flow << YAML::BeginMap;
      sections[i].Visit(*this);
      *out_ << YAML::EndMap;
    }
    in_flow_ = false;
    *out_ << YAML::EndSeq;
  }

 private:
  void Emit(double x) { *out_ << FormatDouble(x); }
  void Emit(int x) { *out_ << x; }
  void Emit(std::uint64_t x) { *out_ << static_cast<unsigned long long>(x); }
  void Emit(bool x) { *out_ << YAML::TrueFalseBool << x; }
  void Emit(const std::string& s) { *out_ << YAML::DoubleQuoted << s; }
  template <class Array>
  void Emit(const Array& xs) {
    *out_ << YAML::Flow << YAML::BeginSeq;
    for (double x : xs) *out_ << FormatDouble(x);
    *out_ << YAML::EndSeq;
  }

  YAML::Emitter* out_;
  bool in_flow_ = false;
};

// Builds the struct as the tree that YAML::Load gives of YamlWriter's text, without writing and
// parsing it: the same scalars in the same order, the same flow and block styles, no comments.
class YamlNodeWriter {
 public:
  explicit YamlNodeWriter(YAML::Node node) : node_(std::move(node)) {}

  template <class T>
  void Field(const char* key, const T& value, const char*, const Check& = {}) {
    node_[key] = Node(value);
  }

  template <class S>
  void Section(const char* key, S& section, const char*) {
    YAML::Node map(YAML::NodeType::Map);
    YamlNodeWriter inner(map);
    section.Visit(inner);
    node_[key] = map;
  }

  template <class S, size_t N>
  void SectionArray(const char* key, std::array<S, N>& sections, const char* help) {
    SectionSpan(key, sections.data(), N, help);
  }
  template <class S>
  void SectionSpan(const char* key, S* sections, size_t n, const char*) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (size_t i = 0; i < n; ++i) {
      YAML::Node map(YAML::NodeType::Map);
      map.SetStyle(YAML::EmitterStyle::Flow);
      YamlNodeWriter inner(map);
      sections[i].Visit(inner);
      list.push_back(map);
    }
    node_[key] = list;
  }

 private:
  static YAML::Node Node(double x) { return YAML::Node(ScalarText(x)); }
  static YAML::Node Node(int x) { return YAML::Node(ScalarText(x)); }
  static YAML::Node Node(std::uint64_t x) { return YAML::Node(ScalarText(x)); }
  static YAML::Node Node(bool x) { return YAML::Node(ScalarText(x)); }
  // as YamlWriter writes it and YAML reads it back: bytes that are no UTF-8 come back otherwise
  static YAML::Node Node(const std::string& s) {
    YAML::Emitter out;
    out << YAML::DoubleQuoted << s;
    return YAML::Load(out.c_str());
  }
  template <class Array>
  static YAML::Node Node(const Array& xs) {
    YAML::Node list(YAML::NodeType::Sequence);
    list.SetStyle(YAML::EmitterStyle::Flow);
    for (double x : xs) list.push_back(FormatDouble(x));
    return list;
  }

  YAML::Node node_;
};

// The whole struct as a YAML tree (YamlNodeWriter).
template <class S>
YAML::Node ToYamlNode(S s) {
  YAML::Node root(YAML::NodeType::Map);
  YamlNodeWriter writer(root);
  s.Visit(writer);
  return root;
}

// The whole struct as a YAML document.
template <class S>
std::string ToYaml(S s, const std::string& header_comment) {
  YAML::Emitter out;
  out << YAML::Comment(header_comment) << YAML::BeginMap;
  YamlWriter writer(&out);
  s.Visit(writer);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace mmbench
