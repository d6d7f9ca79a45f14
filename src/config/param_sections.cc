#include "config/param_sections.h"

namespace mmbench {

ParamSections& ParamSections::operator=(const ParamSections& other) {
  if (this == &other) return *this;
  std::vector<Entry> copy;
  for (const Entry& e : other.entries_) copy.push_back({e.name, e.help, e.section->Clone()});
  entries_ = std::move(copy);
  return *this;
}

void ParamSections::Add(std::string name, std::string help, std::unique_ptr<ParamSection> section) {
  if (Has(name)) throw std::logic_error("parameter section '" + name + "' added twice");
  entries_.push_back({std::move(name), std::move(help), std::move(section)});
}

const ParamSections::Entry* ParamSections::Find(const std::string& name) const {
  for (const Entry& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

}  // namespace mmbench
