// A ParamVisitor on top of one of the field visitors (YamlReader, YamlWriter): what lets them
// walk a parameter struct that only a ParamVisitor can reach.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "config/param_sections.h"
#include "config/param_visitor.h"

namespace mmbench {

// A ParamVisitable as the template visitors take a section: `Visit(V&)` for any V.
struct VisitableSection {
  ParamVisitable* section;
  template <class V>
  void Visit(V& v);
};

template <class V>
class ParamVisitorOn final : public ParamVisitor {
 public:
  explicit ParamVisitorOn(V& inner) : inner_(&inner) {}

  void Field(const char* key, double& value, const char* help, const Check& check) override {
    inner_->Field(key, value, help, check);
  }
  void Field(const char* key, int& value, const char* help, const Check& check) override {
    inner_->Field(key, value, help, check);
  }
  void Field(const char* key, bool& value, const char* help, const Check& check) override {
    inner_->Field(key, value, help, check);
  }
  void Field(const char* key, std::string& value, const char* help, const Check& check) override {
    inner_->Field(key, value, help, check);
  }
  void Field(const char* key, std::vector<double>& value, const char* help,
             const Check& check) override {
    inner_->Field(key, value, help, check);
  }
  using ParamVisitor::Field;

 protected:
  void Fixed(const char* key, DoubleSpan& value, const char* help, const Check& check) override {
    inner_->Field(key, value, help, check);
  }
  void SectionOf(const char* key, ParamVisitable& section, const char* help) override {
    VisitableSection s{&section};
    inner_->Section(key, s, help);
  }
  void SectionsOf(const char* key, const std::vector<ParamVisitable*>& items,
                  const char* help) override {
    std::vector<VisitableSection> sections;
    for (ParamVisitable* item : items) sections.push_back({item});
    inner_->SectionSpan(key, sections.data(), sections.size(), help);
  }

 private:
  V* inner_;
};

template <class V>
void VisitableSection::Visit(V& v) {
  ParamVisitorOn<V> adapter(v);
  section->Visit(adapter);
}

// Section `name` of `sections`, when there is one, visited by `v` as a section of its own.
template <class V>
void VisitParamSection(V& v, ParamSections& sections, const std::string& name) {
  for (ParamSections::Entry& e : sections.entries()) {
    if (e.name != name) continue;
    VisitableSection s{e.section.get()};
    v.Section(e.name.c_str(), s, e.help.c_str());
  }
}

// Every section of `sections` but those named in `skip`, in order.
template <class V>
void VisitParamSectionsBut(V& v, ParamSections& sections, const std::vector<std::string>& skip) {
  for (ParamSections::Entry& e : sections.entries()) {
    if (std::count(skip.begin(), skip.end(), e.name)) continue;
    VisitableSection s{e.section.get()};
    v.Section(e.name.c_str(), s, e.help.c_str());
  }
}

}  // namespace mmbench
