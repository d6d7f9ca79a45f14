#include "render/png_reader.h"

#include <png.h>

#include <stdexcept>

namespace mmbench {

void ReadPng(const std::string& path, Image& image) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw std::runtime_error(path + ": cannot read PNG: " + png.message);
  }
  png.format = PNG_FORMAT_RGB;
  image.Resize(static_cast<int>(png.width), static_cast<int>(png.height));

  // a negative row stride: the first row in memory is the bottom one
  const png_int_32 stride = -3 * image.width;
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), stride, nullptr)) {
    throw std::runtime_error(path + ": cannot read PNG: " + png.message);
  }
}

}  // namespace mmbench
