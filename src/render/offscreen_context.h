// An OpenGL context without a display or a GPU: Mesa's off-screen renderer (OSMesa, llvmpipe).
// MuJoCo then draws into its own off-screen framebuffer, so the context's own buffer stays tiny.
#pragma once

#include <GL/osmesa.h>

#include <array>
#include <cstdint>

namespace mmbench {

class OffscreenContext {
 public:
  // Creates the context (RGBA, 24-bit depth, 8-bit stencil) and makes it current on this
  // thread. Throws std::runtime_error when OSMesa cannot.
  OffscreenContext();
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes this context the calling thread's current one (each renderer calls this before
  // drawing, so several can take turns on one thread). Throws std::runtime_error on failure.
  void MakeCurrent();

 private:
  static constexpr int kSize = 16;  // pixels of the unused default framebuffer, each way
  OSMesaContext context_ = nullptr;
  std::array<std::uint8_t, 4 * kSize * kSize> buffer_{};
};

}  // namespace mmbench
