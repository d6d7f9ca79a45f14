#include "view/controls.h"

#include <GLFW/glfw3.h>

namespace mmbench {
namespace {

struct Binding {
  int key;
  int mods;  // GLFW_MOD_SHIFT, or 0 for any
  Command command;
};

// first match wins: the shifted arrows before the plain ones
constexpr Binding kBindings[] = {
    {GLFW_KEY_SPACE, 0, Command::kPause},
    {GLFW_KEY_RIGHT, GLFW_MOD_SHIFT, Command::kJumpForward},
    {GLFW_KEY_LEFT, GLFW_MOD_SHIFT, Command::kJumpBack},
    {GLFW_KEY_RIGHT, 0, Command::kStepForward},
    {GLFW_KEY_PERIOD, 0, Command::kStepForward},
    {GLFW_KEY_LEFT, 0, Command::kStepBack},
    {GLFW_KEY_COMMA, 0, Command::kStepBack},
    {GLFW_KEY_PAGE_UP, 0, Command::kJumpForward},
    {GLFW_KEY_PAGE_DOWN, 0, Command::kJumpBack},
    {GLFW_KEY_HOME, 0, Command::kStart},
    {GLFW_KEY_END, 0, Command::kEnd},
    {GLFW_KEY_EQUAL, 0, Command::kFaster},
    {GLFW_KEY_KP_ADD, 0, Command::kFaster},
    {GLFW_KEY_UP, 0, Command::kFaster},
    {GLFW_KEY_MINUS, 0, Command::kSlower},
    {GLFW_KEY_KP_SUBTRACT, 0, Command::kSlower},
    {GLFW_KEY_DOWN, 0, Command::kSlower},
    {GLFW_KEY_1, 0, Command::kRealTime},
    {GLFW_KEY_R, 0, Command::kRestart},
    {GLFW_KEY_BACKSPACE, 0, Command::kRestart},
    {GLFW_KEY_C, GLFW_MOD_SHIFT, Command::kPrevCamera},
    {GLFW_KEY_C, 0, Command::kNextCamera},
    {GLFW_KEY_TAB, 0, Command::kNextCamera},
    {GLFW_KEY_T, 0, Command::kTrack},
    {GLFW_KEY_P, 0, Command::kPlot},
    {GLFW_KEY_H, 0, Command::kHelp},
    {GLFW_KEY_F1, 0, Command::kHelp},
    {GLFW_KEY_Q, 0, Command::kQuit},
    {GLFW_KEY_ESCAPE, 0, Command::kQuit},
};

}  // namespace

Command CommandOf(int key, int mods) {
  for (const Binding& b : kBindings) {
    if (b.key == key && (b.mods == 0 || (mods & b.mods) == b.mods)) return b.command;
  }
  return Command::kNone;
}

KeyHelp Help() {
  return {
      "Space\nRight, .  /  Left, ,\nShift+Right, PgUp  /  Shift+Left, PgDn\nHome / End\n"
      "+, Up  /  -, Down  /  1\nR, Backspace\nC, Tab  /  Shift+C\nT\nP\n"
      "left / right drag, wheel\nH, F1\nQ, Esc",
      "pause, resume\none step forward / back (paused)\none second forward / back (replay)\n"
      "first / last state (replay)\nfaster / slower / real time\nrestart\n"
      "next / previous camera\nfree camera follows the robot, or not\nforce plot\n"
      "free camera: orbit / move, zoom\nthese keys\nquit"};
}

}  // namespace mmbench
