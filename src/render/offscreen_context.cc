#include "render/offscreen_context.h"

#include <stdexcept>

namespace mmbench {

OffscreenContext::OffscreenContext() {
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!context_) throw std::runtime_error("OSMesa: cannot create an off-screen OpenGL context");
  try {
    MakeCurrent();
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
}

OffscreenContext::~OffscreenContext() { OSMesaDestroyContext(context_); }

void OffscreenContext::MakeCurrent() {
  if (OSMesaGetCurrentContext() == context_) return;
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize)) {
    throw std::runtime_error("OSMesa: cannot make the off-screen OpenGL context current");
  }
}

}  // namespace mmbench
