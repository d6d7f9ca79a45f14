// The field visitor of config/fields.h behind a virtual interface: a parameter struct written
// with `template <class V> void Visit(V& v)` is read, checked and written through it by code
// compiled apart from the struct (a controller plug-in's parameters, controllers/plugin.h).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "config/fields.h"

namespace mmbench {

class ParamVisitor;

// Something with parameters, walked by a ParamVisitor.
class ParamVisitable {
 public:
  virtual ~ParamVisitable() = default;
  virtual void Visit(ParamVisitor& v) = 0;
};

// A fixed number of doubles in place, e.g. one per task axis.
struct DoubleSpan {
  double* data;
  size_t count;
  size_t size() const { return count; }
  double& operator[](size_t i) const { return data[i]; }
  double* begin() const { return data; }
  double* end() const { return data + count; }
};

class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;
  virtual void Field(const char* key, double& value, const char* help, const Check& check = {}) = 0;
  virtual void Field(const char* key, int& value, const char* help, const Check& check = {}) = 0;
  virtual void Field(const char* key, bool& value, const char* help, const Check& check = {}) = 0;
  virtual void Field(const char* key, std::string& value, const char* help,
                     const Check& check = {}) = 0;
  virtual void Field(const char* key, std::vector<double>& value, const char* help,
                     const Check& check = {}) = 0;
  template <size_t N>
  void Field(const char* key, std::array<double, N>& value, const char* help,
             const Check& check = {}) {
    DoubleSpan span{value.data(), N};
    Fixed(key, span, help, check);
  }

  template <class S>
  void Section(const char* key, S& section, const char* help) {
    Ref<S> ref(section);
    SectionOf(key, ref, help);
  }
  template <class S, size_t N>
  void SectionArray(const char* key, std::array<S, N>& sections, const char* help) {
    std::vector<Ref<S>> refs(sections.begin(), sections.end());
    std::vector<ParamVisitable*> items;
    for (Ref<S>& r : refs) items.push_back(&r);
    SectionsOf(key, items, help);
  }

 protected:
  virtual void Fixed(const char* key, DoubleSpan& value, const char* help, const Check& check) = 0;
  virtual void SectionOf(const char* key, ParamVisitable& section, const char* help) = 0;
  // a list of exactly items.size() maps
  virtual void SectionsOf(const char* key, const std::vector<ParamVisitable*>& items,
                          const char* help) = 0;

 private:
  template <class S>
  class Ref final : public ParamVisitable {
   public:
    Ref(S& s) : s_(&s) {}  // NOLINT: built from each element of a section array
    void Visit(ParamVisitor& v) override { s_->Visit(v); }

   private:
    S* s_;
  };
};

}  // namespace mmbench
