// Controllers from outside mmbench's sources: a shared library built against the installed
// package (find_package(mmbench), target mmbench::core) registers its controllers and their
// parameter sections, and `mmbench --plugin FILE ...` loads it (docs/plugins.md):
//
//   struct MyParams {                      // section my_params of the scenario
//     double kp = 300.0;
//     template <class V> void Visit(V& v) {
//       v.Field("kp", kp, "stiffness (N/m)", mmbench::Check::Range(0.0, 1e5));
//     }
//   };
//   MMBENCH_PLUGIN(registrar) {
//     registrar.AddSection<MyParams>("my_params", "my controller's gains");
//     registrar.AddController("my", "my controller", [](const mmbench::ParamSections& p) {
//       return std::make_unique<My>(p.Get<MyParams>("my_params"));
//     });
//   }
//
// The built-in controllers register themselves the same way (controllers/registry.cc).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "config/param_sections.h"
#include "controllers/controller.h"
#include "controllers/tuning_space.h"

namespace mmbench {

// Raised when the interface of controllers/ changes incompatibly; a plug-in built for another
// is refused.
constexpr int kPluginAbi = 3;

using ControllerFactory = std::function<std::unique_ptr<Controller>(const ParamSections&)>;

class ControllerRegistrar {
 public:
  virtual ~ControllerRegistrar() = default;

  // A section `name` of the scenario holding an S (config/param_sections.h), with S's defaults.
  template <class S>
  void AddSection(const std::string& name, const std::string& help) {
    AddSectionDefaults(name, help, std::make_unique<ParamsOf<S>>());
  }
  // The same for a section whose fields are known only at run time (the Python module's).
  void AddSection(const std::string& name, const std::string& help,
                  std::unique_ptr<ParamSection> defaults) {
    AddSectionDefaults(name, help, std::move(defaults));
  }
  // The controller `id` (the scenario's control.controller), made from the scenario's sections;
  // `tuning`: what `mmbench tune` searches of its sections (controllers/tuning_space.h).
  void AddController(const std::string& id, const std::string& help, ControllerFactory make,
                     TuningSpace tuning = {}) {
    AddControllerType(id, help, std::move(make), std::move(tuning));
  }

 protected:
  virtual void AddControllerType(const std::string& id, const std::string& help,
                                 ControllerFactory make, TuningSpace tuning) = 0;
  virtual void AddSectionDefaults(const std::string& name, const std::string& help,
                                  std::unique_ptr<ParamSection> defaults) = 0;
};

}  // namespace mmbench

// The plug-in's entry point: defines the functions mmbench looks up, the body registering.
#define MMBENCH_PLUGIN(registrar)                                       \
  extern "C" int mmbench_plugin_abi() { return ::mmbench::kPluginAbi; } \
  extern "C" void mmbench_plugin_register(::mmbench::ControllerRegistrar& registrar)
