#include "render/render_size.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>
#include <string>

namespace garcia::render {
namespace {

bool parse_int(std::string_view s, int* out) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, *out);
  return ec == std::errc() && p == end;
}

}  // namespace

ImageSize parse_image_size(std::string_view text) {
  const std::size_t x = text.find_first_of("xX");
  ImageSize size;
  if (x == std::string_view::npos || !parse_int(text.substr(0, x), &size.width) ||
      !parse_int(text.substr(x + 1), &size.height)) {
    throw std::invalid_argument("--size '" + std::string(text) +
                                "' is not WIDTHxHEIGHT in pixels (for example 1280x960)");
  }
  validate_image_size(size);
  return size;
}

void validate_image_size(ImageSize size, int gl_max_side) {
  const int max_side = std::min(kMaxImageSide, gl_max_side);
  if (size.width < kMinImageWidth || size.height < kMinImageHeight || size.width > max_side ||
      size.height > max_side) {
    throw std::invalid_argument("image size " + std::to_string(size.width) + "x" +
                                std::to_string(size.height) + " is out of range: width must be " +
                                std::to_string(kMinImageWidth) + ".." + std::to_string(max_side) +
                                " and height " + std::to_string(kMinImageHeight) + ".." +
                                std::to_string(max_side) + " pixels (for example --size 1280x960)");
  }
}

}  // namespace garcia::render
