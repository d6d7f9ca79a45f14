// The viewer's key bindings, and their help text (docs/viewer.md lists the same).
#pragma once

#include <string>

namespace mmbench {

enum class Command {
  kNone,
  kPause,        // pause or resume
  kStepForward,  // one step forward (pauses)
  kStepBack,     // one step back (pauses; replay)
  kJumpForward,  // one second forward (replay)
  kJumpBack,     // one second back (replay)
  kStart,        // to the first state (replay)
  kEnd,          // to the last state (replay)
  kFaster,       // speed factor x2
  kSlower,       // speed factor /2
  kRealTime,     // speed factor 1
  kRestart,      // the episode from its start
  kNextCamera,   // the next camera: the free one, then the scene's
  kPrevCamera,   // the previous camera
  kTrack,        // the free camera follows the robot, or stays
  kPlot,         // the force plot shown or hidden
  kHelp,         // the key bindings shown or hidden
  kQuit,
};

// The command of GLFW's `key` with modifiers `mods`.
Command CommandOf(int key, int mods);

// The key bindings as the overlay's two columns.
struct KeyHelp {
  std::string keys;
  std::string actions;
};
KeyHelp Help();

}  // namespace mmbench
