#include "render/image.h"

#include <cassert>
#include <cstddef>

namespace garcia::render {

Rgb8 Image::at(int x, int y) const {
  assert(contains(x, y));
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(x)) *
                        3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

}  // namespace garcia::render
