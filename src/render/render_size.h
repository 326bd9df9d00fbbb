// Picture sizes: parsing "--size WxH" and the limits every renderer accepts.
#pragma once

#include <string_view>

#include "render/image.h"

namespace garcia::render {

inline constexpr int kMinImageWidth = 160;   // smallest width with room for map and legend
inline constexpr int kMinImageHeight = 120;  // smallest height
inline constexpr int kMaxImageSide = 8192;   // largest width or height (GL limits may be lower)

// Parses "1280x960" (also "1280X960"); throws std::invalid_argument saying what is wrong.
ImageSize parse_image_size(std::string_view text);

// Throws std::invalid_argument unless kMin* <= size <= min(kMaxImageSide, gl_max_side).
void validate_image_size(ImageSize size, int gl_max_side = kMaxImageSide);

}  // namespace garcia::render
