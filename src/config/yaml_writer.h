// Writes a configuration struct back as YAML, every field with its help text as a comment:
// the resolved scenario that a run leaves beside its results.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "config/fields.h"

namespace mmbench {

// Shortest text that reads back as exactly `x`.
std::string FormatDouble(double x);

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
