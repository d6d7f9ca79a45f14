// A Python controller whose call does not return (a loop in its update) is stopped from outside:
// while a ControllerWatchdog lives, a thread of its own looks every 50 ms at the controllers'
// calls in progress (ControllerCall) and raises KeyboardInterrupt in the thread running one once
// a stop is requested (Ctrl-C, sim/stop_request.h), or TimeoutError once its run's wall-clock
// limit has passed (sim/time_limit.h), at the call's next bytecode. The call then fails as on any
// exception and the episode ends. A call blocked outside the interpreter (time.sleep on a thread
// other than the main one, a loop in C) is beyond its reach: a second Ctrl-C ends the process.
#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>

namespace mmbench {

// A Python call of a controller in progress on this thread; made and destroyed with the GIL
// held. An exception raised for it that the interpreter has not delivered yet is dropped when
// it ends, so none outlives the call.
class ControllerCall {
 public:
  ControllerCall();
  ~ControllerCall();
  ControllerCall(const ControllerCall&) = delete;
  ControllerCall& operator=(const ControllerCall&) = delete;
};

class ControllerWatchdog {
 public:
  ControllerWatchdog();   // starts its thread
  ~ControllerWatchdog();  // stops it; with the GIL held (released while it ends)
  ControllerWatchdog(const ControllerWatchdog&) = delete;
  ControllerWatchdog& operator=(const ControllerWatchdog&) = delete;

 private:
  void Watch();
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace mmbench
