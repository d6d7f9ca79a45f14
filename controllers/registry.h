// The controllers a run may use: the built-in ones (registry.cc) and those of the plug-ins
// loaded (controllers/plugin.h), each with the parameter sections it reads.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "config/param_sections.h"
#include "controllers/controller.h"
#include "controllers/plugin.h"
#include "controllers/tuning_space.h"

namespace mmbench {

// The registered ids: the built-in ones, then each plug-in's, in the order registered.
std::vector<std::string> ControllerIds();

// A new controller `id` made from the sections `params`; throws std::runtime_error for an
// unknown id.
std::unique_ptr<Controller> MakeController(const std::string& id, const ParamSections& params);

// Every registered parameter section with its defaults.
ParamSections DefaultControllerSections();

// Loads the plug-in `path` and registers what it registers; a file loaded before is skipped.
// Throws std::runtime_error saying why it is refused (it cannot be loaded, is no plug-in, was
// built for another interface, registers an id or a section twice, or names one that is not a
// safe name or is one of `reserved`), registering nothing of it.
void LoadControllerPlugin(const std::string& path, const std::vector<std::string>& reserved);

// Registers what `add` registers, as a plug-in's registration would be (the Python module's
// controllers come this way), under the same refusals.
void RegisterControllers(const std::function<void(ControllerRegistrar&)>& add,
                         const std::vector<std::string>& reserved);

// What `mmbench tune` searches for controller `id` (empty: nothing declared); throws
// std::runtime_error for an unknown id.
TuningSpace TuningSpaceOf(const std::string& id);

// What is wrong with the dimension `d` ("'key': why"), or "" when it is well formed.
std::string TunableProblem(const Tunable& d);

// The plug-ins loaded, by absolute path, in the order loaded.
std::vector<std::string> LoadedPlugins();

}  // namespace mmbench
