// An RGB picture as OpenGL reads it back: 8 bits per channel, rows from the bottom up.
#pragma once

#include <cstdint>
#include <vector>

namespace mmbench {

struct Image {
  int width = 0;   // pixels
  int height = 0;  // pixels
  // 3 bytes (r, g, b) per pixel; row 0 is the bottom row
  std::vector<std::uint8_t> rgb;

  // Sizes the pixel buffer for width x height.
  void Resize(int w, int h) {
    width = w;
    height = h;
    rgb.resize(3 * static_cast<size_t>(w) * static_cast<size_t>(h));
  }
};

}  // namespace mmbench
