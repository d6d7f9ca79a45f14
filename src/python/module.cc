// mmbench._mmbench: the C++ side of the Python package (src/python/__init__.py wraps it;
// docs/python.md). Every batch and run releases the GIL; Python controllers take it back.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "batch/ablation.h"
#include "batch/sweep.h"
#include "config/problems.h"
#include "controllers/registry.h"
#include "python/environment.h"
#include "python/interrupt.h"
#include "python/py_controller.h"
#include "python/run_result.h"
#include "record/timeseries.h"
#include "scenario/load.h"
#include "scenario/run_overrides.h"
#include "scene/scene.h"
#include "sim/run_scenario.h"
#include "sim/time_limit.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace mmbench {
namespace {

// The wall-clock limit of each run of a call (none when nullopt), checked as `--time-limit` is.
TimeLimitScope CheckedTimeLimit(std::optional<double> seconds) {
  if (seconds) CheckTimeLimit(*seconds, "time_limit");
  return TimeLimitScope(seconds);
}

Scenario Load(const std::string& path, const std::vector<std::string>& sets,
              const std::string& controller, std::optional<std::uint64_t> seed) {
  return LoadScenario(path, RunOverrides(sets, seed, controller));
}

// The run of `mmbench run` without its files: metrics.json's text, the status, the series.
py::dict Run(const std::string& path, const std::vector<std::string>& sets,
             const std::string& controller, std::optional<std::uint64_t> seed) {
  std::optional<Scenario> scenario;
  std::optional<Timeseries> record;
  EpisodeResult result;
  {
    py::gil_scoped_release release;
    scenario.emplace(Load(path, sets, controller, seed));
    const Scene scene(*scenario);
    record.emplace(scene.index().arm_joints());
    result = RunScenario(scene, *scenario, &*record);
  }
  return RunResultDict(*scenario, *record, result);
}

}  // namespace
}  // namespace mmbench

PYBIND11_MODULE(_mmbench, m) {
  using namespace mmbench;
  m.doc() = "mmbench's C++ core; use the package mmbench (docs/python.md)";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  // numpy's C API looked up here, on the importing thread: two batch threads that both looked it
  // up first (Python controllers' configure) deadlocked, one on its static's guard holding the
  // GIL, the other inside holding the guard and waiting for the GIL
  py::array_t<double>(1);

  m.def(
      "resolved_yaml",
      [](const std::string& path, const std::vector<std::string>& sets,
         const std::string& controller, std::optional<std::uint64_t> seed) {
        py::gil_scoped_release release;
        return ResolvedYaml(Load(path, sets, controller, seed));
      },
      "path"_a, "sets"_a, "controller"_a, "seed"_a);
  m.def(
      "run",
      [](const std::string& path, const std::vector<std::string>& sets,
         const std::string& controller, std::optional<std::uint64_t> seed,
         std::optional<double> time_limit) {
        const TimeLimitScope limit = CheckedTimeLimit(time_limit);
        return Interruptible([&] { return Run(path, sets, controller, seed); });
      },
      "path"_a, "sets"_a, "controller"_a, "seed"_a, "time_limit"_a);
  m.def(
      "ablation",
      [](std::vector<std::string> scenarios, std::vector<std::string> controllers, int seeds,
         int jobs, std::string out, bool force, std::string timeseries,
         std::vector<std::string> sets, std::vector<std::string> baselines,
         std::optional<double> time_limit) {
        const TimeLimitScope limit = CheckedTimeLimit(time_limit);
        AblationOptions o;
        o.scenario_files = std::move(scenarios);
        o.controllers = std::move(controllers);
        o.seeds = seeds;
        o.jobs = jobs;
        o.out = std::move(out);
        o.force = force;
        o.timeseries = std::move(timeseries);
        o.overrides = std::move(sets);
        o.baselines = std::move(baselines);
        Interruptible([&] {
          py::gil_scoped_release release;
          RunAblation(o);
        });
      },
      "scenarios"_a, "controllers"_a, "seeds"_a, "jobs"_a, "out"_a, "force"_a, "timeseries"_a,
      "sets"_a, "baselines"_a, "time_limit"_a);
  m.def(
      "sweep",
      [](std::string file, std::string out, int jobs, const std::string& shard, bool force,
         std::optional<double> time_limit) {
        const TimeLimitScope limit = CheckedTimeLimit(time_limit);
        SweepOptions o;
        o.file = std::move(file);
        o.out = std::move(out);
        o.jobs = jobs;
        o.force = force;
        ParseShard(shard, &o.shard, &o.shards);
        SweepReport r;
        Interruptible([&] {
          py::gil_scoped_release release;
          r = RunSweep(o);
        });
        return py::dict("total"_a = r.total, "skipped"_a = r.skipped, "ran"_a = r.ran,
                        "failed"_a = r.failed);
      },
      "file"_a, "out"_a, "jobs"_a, "shard"_a, "force"_a, "time_limit"_a);
  m.def("load_plugin", &LoadPlugin, "path"_a);
  m.def("controller_ids", &ControllerIds);
  m.def("register_controller", &RegisterPythonController, "id"_a, "cls"_a, "section"_a,
        "defaults"_a, "help"_a);
  AddEnvironment(m);
}
