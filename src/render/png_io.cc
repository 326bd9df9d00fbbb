// Uses libpng's simplified API (png_image), which reports errors through png_image::message
// instead of longjmp, so no setjmp crosses C++ frames.
#include "render/png_io.h"

#include <png.h>

#include <cstring>
#include <stdexcept>

namespace garcia::render {

void write_png(const std::string& path, const Image& img) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgb.size() !=
          static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 3) {
    throw std::invalid_argument("write_png: image '" + path + "' has size " +
                                std::to_string(img.width) + "x" + std::to_string(img.height) +
                                " and " + std::to_string(img.rgb.size()) +
                                " bytes; expected a non-empty image with width*height*3 bytes");
  }
  png_image pi;
  std::memset(&pi, 0, sizeof pi);
  pi.version = PNG_IMAGE_VERSION;
  pi.width = static_cast<png_uint_32>(img.width);
  pi.height = static_cast<png_uint_32>(img.height);
  pi.format = PNG_FORMAT_RGB;
  // A positive row stride means the first row in memory is the top row of the picture.
  const int ok =
      png_image_write_to_file(&pi, path.c_str(), 0, img.rgb.data(), img.width * 3, nullptr);
  if (!ok) {
    const std::string why = pi.message;
    png_image_free(&pi);
    throw std::runtime_error("cannot write PNG '" + path + "': " + why +
                             " (check that the directory exists and is writable)");
  }
}

Image read_png(const std::string& path) {
  png_image pi;
  std::memset(&pi, 0, sizeof pi);
  pi.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&pi, path.c_str())) {
    const std::string why = pi.message;
    png_image_free(&pi);
    throw std::runtime_error("cannot read PNG '" + path + "': " + why);
  }
  pi.format = PNG_FORMAT_RGB;
  Image img;
  img.width = static_cast<int>(pi.width);
  img.height = static_cast<int>(pi.height);
  img.rgb.resize(PNG_IMAGE_SIZE(pi));
  // Composite any alpha over white, so transparent pixels read as the page colour.
  png_color white{255, 255, 255};
  if (!png_image_finish_read(&pi, &white, img.rgb.data(), img.width * 3, nullptr)) {
    const std::string why = pi.message;
    png_image_free(&pi);
    throw std::runtime_error("cannot decode PNG '" + path + "': " + why);
  }
  return img;
}

}  // namespace garcia::render
