#include "controllers/registry.h"

#include <functional>
#include <stdexcept>
#include <utility>

#include "controllers/joint_pd_hold.h"

namespace mmbench {
namespace {

using Factory = std::function<std::unique_ptr<Controller>(const Scenario&)>;

const std::vector<std::pair<std::string, Factory>>& Table() {
  static const std::vector<std::pair<std::string, Factory>> table = {
      {"joint_pd", [](const Scenario& s) { return std::make_unique<JointPdHold>(s.joint_pd); }},
  };
  return table;
}

}  // namespace

std::vector<std::string> ControllerIds() {
  std::vector<std::string> ids;
  for (const auto& entry : Table()) ids.push_back(entry.first);
  return ids;
}

std::unique_ptr<Controller> MakeController(const std::string& id, const Scenario& scenario) {
  for (const auto& entry : Table()) {
    if (entry.first == id) return entry.second(scenario);
  }
  throw std::runtime_error("unknown controller '" + id + "'");
}

}  // namespace mmbench
