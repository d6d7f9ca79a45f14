#include "view/window.h"

#include <GLFW/glfw3.h>

#include <cstdlib>

namespace mmbench {
namespace {

std::string glfw_error;  // GLFW's last message

void KeepError(int, const char* message) { glfw_error = message; }

Window* Of(GLFWwindow* w) { return static_cast<Window*>(glfwGetWindowUserPointer(w)); }

}  // namespace

Window::Window(int width, int height, const std::string& title) {
  glfwSetErrorCallback(KeepError);
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    throw NoDisplay(
        "no display: DISPLAY is not set (on a machine without one, run it under "
        "xvfb-run -a, or use mmbench render)");
  }
  if (!glfwInit()) throw NoDisplay("no display: GLFW cannot start: " + glfw_error);
  glfwWindowHint(GLFW_SAMPLES, 0);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw NoDisplay("no display: cannot open an OpenGL window on " +
                    std::string(display ? display : "") + ": " + glfw_error);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, Key);
  glfwSetMouseButtonCallback(window_, Button);
  glfwSetCursorPosCallback(window_, Cursor);
  glfwSetScrollCallback(window_, Scroll);
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void Window::Poll() { glfwPollEvents(); }
bool Window::ShouldClose() const { return glfwWindowShouldClose(window_); }
void Window::Close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::Swap() { glfwSwapBuffers(window_); }
void Window::FramebufferSize(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}

void Window::Key(GLFWwindow* w, int key, int, int action, int mods) {
  Window* self = Of(w);
  if (action != GLFW_RELEASE && self->input_) self->input_->OnKey(key, mods);
}

void Window::Button(GLFWwindow* w, int button, int action, int mods) {
  Window* self = Of(w);
  self->button_ = action == GLFW_PRESS ? button : -1;
  self->shift_ = (mods & GLFW_MOD_SHIFT) != 0;
  glfwGetCursorPos(w, &self->x_, &self->y_);
}

void Window::Cursor(GLFWwindow* w, double x, double y) {
  Window* self = Of(w);
  const double dx = x - self->x_, dy = y - self->y_;
  self->x_ = x;
  self->y_ = y;
  if (self->button_ < 0 || !self->input_) return;
  int width = 0, height = 0;
  glfwGetWindowSize(w, &width, &height);
  if (height > 0) self->input_->OnDrag(self->button_, self->shift_, dx / height, dy / height);
}

void Window::Scroll(GLFWwindow* w, double, double dy) {
  Window* self = Of(w);
  if (self->input_) self->input_->OnScroll(dy);
}

}  // namespace mmbench
