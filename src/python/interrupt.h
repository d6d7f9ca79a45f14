// A user's Ctrl-C during a run, an ablation or a sweep of the Python module: the work stops
// (sim/stop_request.h) and Python gets KeyboardInterrupt, as it would from Python code. The
// interpreter's own handler never runs while the GIL is released for the work, so a SIGINT
// handler of the module's own requests the stop, and also tells the interpreter (whose main
// thread, blocked in a Python controller's time.sleep, then wakes with KeyboardInterrupt); a
// Python controller that loops is stopped by the watchdog (python/controller_watchdog.h). A
// second Ctrl-C before the work has stopped ends the process as Ctrl-C does by default.
#pragma once

#include <pybind11/pybind11.h>
#include <signal.h>

#include <type_traits>

#include "python/controller_watchdog.h"
#include "sim/stop_request.h"

namespace mmbench {

// While alive, on Python's main thread and with Python's default SIGINT handling, SIGINT
// requests a stop; the handler before is put back after.
class SigintStops {
 public:
  SigintStops();
  ~SigintStops();
  SigintStops(const SigintStops&) = delete;
  SigintStops& operator=(const SigintStops&) = delete;

 private:
  bool installed_ = false;
  struct sigaction before_ = {};
};

// Throws the exception of a signal handler of Python's that a signal during the work left to run
// (KeyboardInterrupt for SIGINT), so that none is raised after the call in what Python does next.
void ThrowPendingSignals();

// `work()` (called with the GIL held; it releases it) under SigintStops and a ControllerWatchdog,
// its Interrupted raised in Python as KeyboardInterrupt.
template <class F>
auto Interruptible(F&& work) -> decltype(work()) {
  const SigintStops stops;
  const ControllerWatchdog watchdog;
  try {
    if constexpr (std::is_void_v<decltype(work())>) {
      work();
      ThrowPendingSignals();
    } else {
      auto result = work();
      ThrowPendingSignals();
      return result;
    }
  } catch (const Interrupted&) {
    ThrowPendingSignals();
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw pybind11::error_already_set();
  }
}

}  // namespace mmbench
