// The one place where controller ids map to controller classes. To add a controller, write its
// class and add one line to the table in registry.cc (README: "Writing a controller").
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "scenario/scenario.h"

namespace mmbench {

// The registered ids, in table order.
std::vector<std::string> ControllerIds();

// A new controller `id` built from the scenario's parameters; throws for an unknown id.
std::unique_ptr<Controller> MakeController(const std::string& id, const Scenario& scenario);

}  // namespace mmbench
