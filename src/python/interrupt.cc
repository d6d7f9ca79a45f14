#include "python/interrupt.h"

namespace py = pybind11;

namespace mmbench {
namespace {

void OnSigint(int) {
  if (StopRequested()) {  // the second: as if the module had never handled it
    signal(SIGINT, SIG_DFL);
    raise(SIGINT);
    return;
  }
  RequestStop();
  PyErr_SetInterruptEx(SIGINT);  // async-signal-safe
}

}  // namespace

SigintStops::SigintStops() {
  ClearStopRequest();
  py::module_ threading = py::module_::import("threading");
  py::module_ signal_module = py::module_::import("signal");
  const bool main = threading.attr("current_thread")().is(threading.attr("main_thread")());
  const bool default_handler = signal_module.attr("getsignal")(signal_module.attr("SIGINT"))
                                   .is(signal_module.attr("default_int_handler"));
  if (!main || !default_handler) return;
  struct sigaction action = {};
  action.sa_handler = OnSigint;
  sigemptyset(&action.sa_mask);
  installed_ = sigaction(SIGINT, &action, &before_) == 0;
}

SigintStops::~SigintStops() {
  if (installed_) sigaction(SIGINT, &before_, nullptr);
}

void ThrowPendingSignals() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

}  // namespace mmbench
