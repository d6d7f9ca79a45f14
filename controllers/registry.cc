#include "controllers/registry.h"

#include <functional>
#include <stdexcept>
#include <utility>

#include "controllers/joint_pd_hold.h"
#include "controllers/task_impedance.h"

namespace mmbench {
namespace {

using Factory = std::function<std::unique_ptr<Controller>(const Scenario&)>;

std::unique_ptr<Controller> Task(const Scenario& s, TaskControllerVariant variant) {
  return std::make_unique<TaskImpedanceController>(s.task_control, variant, s.joint_pd);
}

const std::vector<std::pair<std::string, Factory>>& Table() {
  static const std::vector<std::pair<std::string, Factory>> table = {
      // the paper's ablation: C4 impedance, C3 + UDE, C2 + coupling model, C1 + extended UDE
      {"C1",
       [](const Scenario& s) {
         return Task(s, {true, true, true});
       }},
      {"C2",
       [](const Scenario& s) {
         return Task(s, {true, true, false});
       }},
      {"C3",
       [](const Scenario& s) {
         return Task(s, {true, false, false});
       }},
      {"C4",
       [](const Scenario& s) {
         return Task(s, {false, false, false});
       }},
      // beyond the paper: C1 feeding the net coupling forward (docs/controllers.md)
      {"C1_full",
       [](const Scenario& s) {
         return Task(s, {true, true, true, true});
       }},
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
