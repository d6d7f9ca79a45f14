// Named parameter sections of a scenario whose types the scenario does not know: each
// controller's own (controllers/plugin.h). A section holds a parameter struct S (Visit(V&) as in
// config/fields.h) with its defaults, may check itself against the facts of the run
// (CrossCheck), and is copied with the scenario.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "config/param_visitor.h"

namespace mmbench {

// What a section may be checked against beyond its own values.
struct SectionFacts {
  double control_period = 0.0;  // s
  int arm_joints = 0;
};

// A problem a section's CrossCheck found: the key below the section, and what is wrong.
struct ParamProblem {
  std::string key;
  std::string message;
};

class ParamSection : public ParamVisitable {
 public:
  virtual std::unique_ptr<ParamSection> Clone() const = 0;
  virtual std::vector<ParamProblem> CrossCheck(const SectionFacts& facts) const = 0;
};

// The section of the struct S; S may have
//   std::vector<ParamProblem> CrossCheck(const SectionFacts&) const
// for the checks that involve more than one field or the run.
template <class S>
class ParamsOf final : public ParamSection {
 public:
  S value;

  void Visit(ParamVisitor& v) override { value.Visit(v); }
  std::unique_ptr<ParamSection> Clone() const override {
    return std::make_unique<ParamsOf<S>>(*this);
  }
  std::vector<ParamProblem> CrossCheck(const SectionFacts& facts) const override {
    if constexpr (HasCrossCheck<S>::value) {
      return value.CrossCheck(facts);
    } else {
      (void)facts;
      return {};
    }
  }

 private:
  template <class T, class = void>
  struct HasCrossCheck : std::false_type {};
  template <class T>
  struct HasCrossCheck<T, std::void_t<decltype(std::declval<const T&>().CrossCheck(
                              std::declval<const SectionFacts&>()))>> : std::true_type {};
};

// Sections by name, in the order they were added; copies are deep.
class ParamSections {
 public:
  struct Entry {
    std::string name, help;
    std::unique_ptr<ParamSection> section;
  };

  ParamSections() = default;
  ParamSections(const ParamSections& other) { *this = other; }
  ParamSections& operator=(const ParamSections& other);
  ParamSections(ParamSections&&) = default;
  ParamSections& operator=(ParamSections&&) = default;

  void Add(std::string name, std::string help, std::unique_ptr<ParamSection> section);
  bool Has(const std::string& name) const { return Find(name) != nullptr; }
  const std::vector<Entry>& entries() const { return entries_; }
  std::vector<Entry>& entries() { return entries_; }

  // The struct of section `name`; throws std::logic_error when there is none of type S.
  template <class S>
  S& Get(const std::string& name) {
    return const_cast<S&>(std::as_const(*this).Get<S>(name));
  }
  template <class S>
  const S& Get(const std::string& name) const {
    const Entry* e = Find(name);
    const auto* typed = e ? dynamic_cast<const ParamsOf<S>*>(e->section.get()) : nullptr;
    if (!typed) throw std::logic_error("no parameter section '" + name + "' of the type asked");
    return typed->value;
  }

 private:
  const Entry* Find(const std::string& name) const;
  std::vector<Entry> entries_;
};

}  // namespace mmbench
