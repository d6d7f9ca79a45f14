// PNG files read back through libpng's simplified API (the frames that a grid tiles).
#pragma once

#include <string>

#include "render/image.h"

namespace mmbench {

// Reads `path` into `image` as 8-bit RGB, rows from the bottom up as WritePng takes them. Throws
// std::runtime_error naming the path and libpng's message.
void ReadPng(const std::string& path, Image& image);

}  // namespace mmbench
