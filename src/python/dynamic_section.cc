#include "python/dynamic_section.h"

#include <stdexcept>

namespace mmbench {

void DynamicSection::Visit(ParamVisitor& v) {
  for (DynamicField& f : fields_) {
    std::visit([&](auto& value) { v.Field(f.key.c_str(), value, help_.c_str()); }, f.value);
  }
}

const DynamicSection& GetDynamicSection(const ParamSections& sections, const std::string& name) {
  for (const ParamSections::Entry& e : sections.entries()) {
    if (e.name != name) continue;
    if (const auto* s = dynamic_cast<const DynamicSection*>(e.section.get())) return *s;
  }
  throw std::logic_error("no Python parameter section '" + name + "'");
}

}  // namespace mmbench
