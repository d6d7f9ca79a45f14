#include "controllers/registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "config/safe_name.h"
#include "controllers/admittance.h"
#include "controllers/admittance_params.h"
#include "controllers/joint_pd_hold.h"
#include "controllers/joint_pd_params.h"
#include "controllers/osc_hybrid.h"
#include "controllers/parallel_force_position.h"
#include "controllers/parallel_force_position_params.h"
#include "controllers/plugin.h"
#include "controllers/task_control_params.h"
#include "controllers/task_impedance.h"

namespace mmbench {
namespace {

struct ControllerType {
  std::string id, help;
  ControllerFactory make;
  TuningSpace tuning;
};

// What a registrar collects: every section and controller of one source, registered together.
class Collected final : public ControllerRegistrar {
 public:
  std::vector<ControllerType> controllers;
  ParamSections sections;

 protected:
  void AddControllerType(const std::string& id, const std::string& help, ControllerFactory make,
                         TuningSpace tuning) override {
    controllers.push_back({id, help, std::move(make), std::move(tuning)});
  }
  void AddSectionDefaults(const std::string& name, const std::string& help,
                          std::unique_ptr<ParamSection> defaults) override {
    sections.Add(name, help, std::move(defaults));
  }
};

std::unique_ptr<Controller> Task(const ParamSections& p, TaskControllerVariant variant) {
  return std::make_unique<TaskImpedanceController>(p.Get<TaskControlConfig>(kTaskControlSection),
                                                   variant, p.Get<JointPdConfig>(kJointPdSection));
}

// what tune searches of C1-C4: the impedance's stiffness and damping, translational and
// rotational, the force gain on the wall's normal (y of {I}), and each UDE filter's bandwidth
TuningSpace TaskTuning(TaskControllerVariant variant) {
  TuningSpace space{
      {"task_control.K_d", {0, 1, 2}, 20.0, 10000.0, true, "translational stiffness (N/m)"},
      {"task_control.D_d", {0, 1, 2}, 0.2, 200.0, true, "translational damping (N s/m)"},
      {"task_control.K_d", {3, 4, 5}, 2.0, 200.0, true, "rotational stiffness (N m/rad)"},
      {"task_control.D_d", {3, 4, 5}, 0.1, 100.0, true, "rotational damping (N m s/rad)"},
      {"task.K_f", {1}, 0.5, 50.0, true, "force gain on the wall's normal (-)"}};
  if (variant.ude) {
    space.push_back({"task_control.G_f2_bandwidth_scale",
                     {},
                     0.25,
                     4.0,
                     true,
                     "bandwidth of the feedback UDE's filters (-)"});
  }
  if (variant.extended_ude) {
    space.push_back({"task_control.G_f1_bandwidth_scale",
                     {},
                     0.25,
                     4.0,
                     true,
                     "bandwidth of the extended UDE's filters (-)"});
  }
  return space;
}

void AddTask(ControllerRegistrar& r, const std::string& id, const std::string& help,
             TaskControllerVariant variant) {
  r.AddController(
      id, help, [variant](const ParamSections& p) { return Task(p, variant); },
      TaskTuning(variant));
}

// what tune searches of the admittance: its translational and rotational spring and mass,
// the damping ratio of the free axes and the damping of the force-controlled ones
const TuningSpace kAdmittanceTuning{
    {"admittance.stiffness", {0, 1, 2}, 20.0, 2000.0, true, "translational spring (N/m)"},
    {"admittance.mass", {0, 1, 2}, 0.8, 80.0, true, "translational mass (kg)"},
    {"admittance.stiffness", {3, 4, 5}, 2.0, 200.0, true, "rotational spring (N m/rad)"},
    {"admittance.mass", {3, 4, 5}, 0.08, 8.0, true, "rotational mass (kg m^2)"},
    {"admittance.damping_ratio", {0, 1, 2, 3, 4, 5}, 0.25, 4.0, true, "damping ratio (-)"},
    {"admittance.force_damping",
     {0, 1, 2},
     18.0,
     1800.0,
     true,
     "damping on the force-controlled axes (N s/m)"}};

// what tune searches of parallel_fp: the position PD, translational and rotational, and the
// force PI's two gains
const TuningSpace kParallelFpTuning{
    {"parallel_fp.K_P", {0, 1, 2}, 20.0, 2000.0, true, "translational stiffness (N/m)"},
    {"parallel_fp.D", {0, 1, 2}, 8.0, 800.0, true, "translational damping (N s/m)"},
    {"parallel_fp.K_P", {3, 4, 5}, 2.0, 200.0, true, "rotational stiffness (N m/rad)"},
    {"parallel_fp.D", {3, 4, 5}, 0.2, 20.0, true, "rotational damping (N m s/rad)"},
    {"parallel_fp.K_F", {}, 0.5, 50.0, true, "proportional force gain (-)"},
    {"parallel_fp.K_I", {}, 1.3, 130.0, true, "integral force gain (1/s)"}};

void RegisterBuiltIns(ControllerRegistrar& r) {
  r.AddSection<JointPdConfig>(kJointPdSection, "joint PD hold (controller joint_pd)");
  r.AddSection<TaskControlConfig>(kTaskControlSection, "the task-space controllers C1-C4");
  // the paper's ablation: C4 impedance, C3 + UDE, C2 + coupling model, C1 + extended UDE
  AddTask(r, "C1", "extended UDE (the paper's)", {true, true, true});
  AddTask(r, "C2", "UDE and the coupling model", {true, true, false});
  AddTask(r, "C3", "UDE", {true, false, false});
  AddTask(r, "C4", "impedance control", {false, false, false});
  // beyond the paper: C1 feeding the net coupling forward (docs/controllers.md)
  AddTask(r, "C1_full", "C1 with the net coupling fed forward", {true, true, true, true});
  // the field's standard motion/force controllers (docs/controllers.md)
  r.AddSection<AdmittanceConfig>(kAdmittanceSection, "admittance control (controller admittance)");
  r.AddSection<ParallelFpConfig>(kParallelFpSection,
                                 "parallel force/position control (controller parallel_fp)");
  r.AddController(
      "admittance", "admittance control (ros2_controllers' admittance_controller)",
      [](const ParamSections& p) {
        return std::make_unique<AdmittanceController>(p.Get<AdmittanceConfig>(kAdmittanceSection),
                                                      p.Get<JointPdConfig>(kJointPdSection));
      },
      kAdmittanceTuning);
  r.AddController(
      "parallel_fp", "parallel force/position control (Chiaverini and Sciavicco 1993)",
      [](const ParamSections& p) {
        return std::make_unique<ParallelForcePositionController>(
            p.Get<ParallelFpConfig>(kParallelFpSection), p.Get<JointPdConfig>(kJointPdSection));
      },
      kParallelFpTuning);
  // Khatib's operational-space hybrid force/motion control; tune searches its motion stiffness
  // (translational, rotational) and damping ratio, and its force PI and force-axis damping
  r.AddSection<OscHybridConfig>(kOscHybridSection, "operational-space hybrid control (osc_hybrid)");
  r.AddController(
      "osc_hybrid", "operational-space hybrid force/motion control (Khatib 1987)",
      [](const ParamSections& p) {
        return std::make_unique<OscHybridController>(p.Get<OscHybridConfig>(kOscHybridSection));
      },
      {{"osc_hybrid.motion_stiffness_task", {0, 1, 2}, 10.0, 1000.0, true, "translational (1/s^2)"},
       {"osc_hybrid.motion_stiffness_task", {3, 4, 5}, 10.0, 3000.0, true, "rotational (1/s^2)"},
       {"osc_hybrid.motion_damping_ratio_task", {0, 1, 2, 3, 4, 5}, 0.3, 3.0, true, "ratio (-)"},
       {"osc_hybrid.contact_wrench_stiffness_task", {}, 0.2, 30.0, true, "force kp (-)"},
       {"osc_hybrid.contact_wrench_integral_task", {}, 0.5, 200.0, true, "force ki (1/s)"},
       {"osc_hybrid.contact_damping_task", {}, 1.0, 200.0, true, "force axes' damping (1/s)"}});
  r.AddController("joint_pd", "joint PD hold of the start configuration",
                  [](const ParamSections& p) {
                    return std::make_unique<JointPdHold>(p.Get<JointPdConfig>(kJointPdSection));
                  });
}

struct Registry {
  std::mutex mutex;
  std::vector<ControllerType> controllers;
  ParamSections sections;
  std::vector<std::string> plugins;

  Registry() {
    Collected builtin;
    RegisterBuiltIns(builtin);
    controllers = std::move(builtin.controllers);
    sections = std::move(builtin.sections);
  }
  const ControllerType* Find(const std::string& id) const {
    for (const ControllerType& c : controllers) {
      if (c.id == id) return &c;
    }
    return nullptr;
  }
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

// why the collected registrations of `path` cannot join `r`, or ""
std::string Refusal(const Collected& c, const Registry& r,
                    const std::vector<std::string>& reserved) {
  std::vector<std::string> names;
  for (const ControllerType& t : c.controllers) {
    if (!IsSafeName(t.id))
      return "its controller id '" + t.id + "' is no safe name (A-Z a-z 0-9 _ . -)";
    if (r.Find(t.id) || std::count(names.begin(), names.end(), t.id)) {
      return "its controller id '" + t.id + "' is registered already";
    }
    names.push_back(t.id);
    for (const Tunable& d : t.tuning) {
      const std::string bad = TunableProblem(d);
      if (!bad.empty()) return "its controller '" + t.id + "' tunes " + bad;
    }
  }
  for (const ParamSections::Entry& e : c.sections.entries()) {
    if (!IsSafeName(e.name)) return "its section '" + e.name + "' is no safe name";
    if (r.sections.Has(e.name)) return "its section '" + e.name + "' is registered already";
    if (std::count(reserved.begin(), reserved.end(), e.name)) {
      return "its section '" + e.name + "' is a key of the scenario itself";
    }
  }
  if (c.controllers.empty()) return "it registers no controller";
  return "";
}

// what `add` registers joins `r`, all of it or (throwing why) nothing
void Register(Registry& r, const std::function<void(ControllerRegistrar&)>& add,
              const std::vector<std::string>& reserved) {
  Collected c;
  try {
    add(c);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("its registration failed: ") + e.what());
  } catch (...) {
    throw std::runtime_error("its registration failed: it threw something not a std::exception");
  }
  const std::string refusal = Refusal(c, r, reserved);
  if (!refusal.empty()) throw std::runtime_error(refusal);
  for (ControllerType& t : c.controllers) r.controllers.push_back(std::move(t));
  for (ParamSections::Entry& e : c.sections.entries()) {
    r.sections.Add(e.name, e.help, std::move(e.section));
  }
}

}  // namespace

std::vector<std::string> ControllerIds() {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> ids;
  for (const ControllerType& c : r.controllers) ids.push_back(c.id);
  return ids;
}

std::unique_ptr<Controller> MakeController(const std::string& id, const ParamSections& params) {
  Registry& r = TheRegistry();
  ControllerFactory make;
  {
    const std::lock_guard<std::mutex> lock(r.mutex);
    const ControllerType* c = r.Find(id);
    if (!c) throw std::runtime_error("unknown controller '" + id + "'");
    make = c->make;
  }
  // a plug-in's factory may throw anything, or make nothing
  std::unique_ptr<Controller> controller;
  try {
    controller = make(params);
  } catch (const std::exception&) {
    throw;
  } catch (...) {
    throw std::runtime_error("controller '" + id + "': its factory threw something not a " +
                             "std::exception");
  }
  if (!controller) throw std::runtime_error("controller '" + id + "': its factory made none");
  return controller;
}

ParamSections DefaultControllerSections() {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  return r.sections;
}

void LoadControllerPlugin(const std::string& path, const std::vector<std::string>& reserved) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path file = fs::canonical(path, error);
  if (error || !fs::is_regular_file(file)) {
    throw std::runtime_error("no such file");
  }
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  if (std::count(r.plugins.begin(), r.plugins.end(), file.string())) return;
  // never closed: the controllers it makes run its code
  void* library = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library) throw std::runtime_error(dlerror());
  auto abi = reinterpret_cast<int (*)()>(dlsym(library, "mmbench_plugin_abi"));
  auto entry =
      reinterpret_cast<void (*)(ControllerRegistrar&)>(dlsym(library, "mmbench_plugin_register"));
  if (!abi || !entry) {
    throw std::runtime_error("no mmbench plug-in (it defines no MMBENCH_PLUGIN)");
  }
  if (abi() != kPluginAbi) {
    throw std::runtime_error("built for plug-in interface " + std::to_string(abi()) +
                             ", this mmbench has " + std::to_string(kPluginAbi) +
                             "; rebuild it against this mmbench");
  }
  Register(r, entry, reserved);
  r.plugins.push_back(file.string());
}

void RegisterControllers(const std::function<void(ControllerRegistrar&)>& add,
                         const std::vector<std::string>& reserved) {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  Register(r, add, reserved);
}

TuningSpace TuningSpaceOf(const std::string& id) {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  const ControllerType* c = r.Find(id);
  if (!c) throw std::runtime_error("unknown controller '" + id + "'");
  return c->tuning;
}

std::string TunableProblem(const Tunable& d) {
  const std::string what = "'" + d.key + "'";
  if (d.key.find('.') == std::string::npos || d.key.front() == '.' || d.key.back() == '.') {
    return what + ": the key is no section.field";
  }
  for (int e : d.elements) {
    if (e < 0 || e > 1000) return what + ": element " + std::to_string(e) + " is out of range";
  }
  if (!std::isfinite(d.lo) || !std::isfinite(d.hi) || !(d.lo < d.hi)) {
    return what + ": its bounds are not finite with lo < hi";
  }
  if (d.log && d.lo <= 0.0) return what + ": a log-scaled dimension needs bounds > 0";
  return "";
}

std::vector<std::string> LoadedPlugins() {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  return r.plugins;
}

}  // namespace mmbench
