#include "python/controller_watchdog.h"

#include <pybind11/pybind11.h>
#include <pythread.h>

#include <chrono>
#include <map>
#include <optional>

#include "sim/stop_request.h"
#include "sim/time_limit.h"

namespace py = pybind11;

namespace mmbench {
namespace {

struct Call {
  unsigned long thread = 0;  // the interpreter's id of the thread making it
  std::optional<Deadline> deadline;
  bool raised = false;  // an exception was raised in it
};

// the calls in progress; their raising and ending are serialised by the GIL as well
std::mutex calls_mutex;
std::map<const ControllerCall*, Call> calls;

// what to raise in `call` now, if anything
PyObject* Due(const Call& call) {
  if (StopRequested()) return PyExc_KeyboardInterrupt;
  if (call.deadline && std::chrono::steady_clock::now() >= *call.deadline) {
    return PyExc_TimeoutError;
  }
  return nullptr;
}

bool AnyDue() {
  const std::lock_guard<std::mutex> lock(calls_mutex);
  for (const auto& [key, call] : calls) {
    if (Due(call)) return true;
  }
  return false;
}

// with the GIL held: raised again at every look, for a call that catches the first
void RaiseInDueCalls() {
  const std::lock_guard<std::mutex> lock(calls_mutex);
  for (auto& [key, call] : calls) {
    if (PyObject* exception = Due(call)) {
      PyThreadState_SetAsyncExc(call.thread, exception);
      call.raised = true;
    }
  }
}

}  // namespace

ControllerCall::ControllerCall() {
  const std::lock_guard<std::mutex> lock(calls_mutex);
  calls[this] = {PyThread_get_thread_ident(), ThisThreadsDeadline(), false};
}

ControllerCall::~ControllerCall() {
  const std::lock_guard<std::mutex> lock(calls_mutex);
  const auto it = calls.find(this);
  if (it->second.raised) PyThreadState_SetAsyncExc(it->second.thread, nullptr);
  calls.erase(it);
}

ControllerWatchdog::ControllerWatchdog() : thread_([this] { Watch(); }) {}

ControllerWatchdog::~ControllerWatchdog() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  const py::gil_scoped_release release;  // the thread may be waiting for it
  thread_.join();
}

void ControllerWatchdog::Watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, std::chrono::milliseconds(50), [this] { return stop_; })) {
    lock.unlock();
    if (AnyDue()) {
      const py::gil_scoped_acquire gil;
      RaiseInDueCalls();
    }
    lock.lock();
  }
}

}  // namespace mmbench
