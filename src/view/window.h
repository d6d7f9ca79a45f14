// A window with its own OpenGL context (GLFW, which loads Debian's libGL), and its input.
#pragma once

#include <stdexcept>
#include <string>

struct GLFWwindow;

namespace mmbench {

// No display to open a window on (no $DISPLAY, or the X server refuses a GL window).
class NoDisplay : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the window's input goes to.
class InputHandler {
 public:
  virtual ~InputHandler() = default;
  // A key pressed or repeated: GLFW's key and modifier bits.
  virtual void OnKey(int key, int mods) = 0;
  // The cursor moved by dx, dy (a fraction of the window's height) with `button` (GLFW's) held.
  virtual void OnDrag(int button, bool shift, double dx, double dy) = 0;
  // The wheel turned by dy notches.
  virtual void OnScroll(double dy) = 0;
};

class Window {
 public:
  // Opens a width x height window titled `title`, its GL context current on this thread.
  // Throws NoDisplay when there is no display or no GL window on it.
  Window(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // Input goes to `handler` (which must outlive its use) from the next Poll on.
  void SetInput(InputHandler* handler) { input_ = handler; }
  // Handles the pending events.
  void Poll();
  bool ShouldClose() const;
  void Close();
  // Shows the picture drawn.
  void Swap();
  // The drawing area (pixels).
  void FramebufferSize(int& width, int& height) const;

 private:
  static void Key(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void Button(GLFWwindow* w, int button, int action, int mods);
  static void Cursor(GLFWwindow* w, double x, double y);
  static void Scroll(GLFWwindow* w, double dx, double dy);

  GLFWwindow* window_ = nullptr;
  InputHandler* input_ = nullptr;
  int button_ = -1;  // the mouse button held, -1: none
  bool shift_ = false;
  double x_ = 0.0, y_ = 0.0;  // the cursor (screen coordinates)
};

}  // namespace mmbench
