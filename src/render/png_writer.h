// PNG files through libpng's simplified API.
#pragma once

#include <string>

#include "render/image.h"

namespace mmbench {

// Writes `image` to `path` as an 8-bit RGB PNG, favouring speed over file size (frames are
// intermediate files for the video). Throws std::runtime_error naming the path and libpng's
// message.
void WritePng(const std::string& path, const Image& image);

}  // namespace mmbench
