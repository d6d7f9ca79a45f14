// A parameter section whose fields are known only at run time: the section of a Python
// controller, its fields and their types taken from a dict of defaults. Read, checked and
// written through the ParamVisitor as every other section (config/param_sections.h).
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "config/param_sections.h"

namespace mmbench {

using DynamicValue = std::variant<double, int, bool, std::string, std::vector<double>>;

struct DynamicField {
  std::string key;
  DynamicValue value;  // the default, then the scenario's value
};

class DynamicSection final : public ParamSection {
 public:
  explicit DynamicSection(std::vector<DynamicField> fields, std::string help = "")
      : fields_(std::move(fields)), help_(std::move(help)) {}

  const std::vector<DynamicField>& fields() const { return fields_; }

  void Visit(ParamVisitor& v) override;
  std::unique_ptr<ParamSection> Clone() const override {
    return std::make_unique<DynamicSection>(*this);
  }
  std::vector<ParamProblem> CrossCheck(const SectionFacts&) const override { return {}; }

 private:
  std::vector<DynamicField> fields_;
  std::string help_;  // of every field
};

// The section `name` of `sections`; throws std::logic_error when it is none or not dynamic.
const DynamicSection& GetDynamicSection(const ParamSections& sections, const std::string& name);

}  // namespace mmbench
