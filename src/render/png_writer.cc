#include "render/png_writer.h"

#include <png.h>

#include <stdexcept>

namespace mmbench {

void WritePng(const std::string& path, const Image& image) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  png.flags = PNG_IMAGE_FLAG_FAST;

  // a negative row stride: the first row in memory is the bottom one
  const png_int_32 stride = -3 * image.width;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), stride, nullptr)) {
    throw std::runtime_error(path + ": cannot write PNG: " + png.message);
  }
}

}  // namespace mmbench
