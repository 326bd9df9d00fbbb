// PNG files through libpng: 8-bit RGB out, any common PNG in (converted to 8-bit RGB).
#pragma once

#include <string>

#include "render/image.h"

namespace garcia::render {

// Writes img as an 8-bit RGB PNG; throws std::runtime_error naming the file on failure.
void write_png(const std::string& path, const Image& img);

// Reads a PNG (gray, palette, alpha or 16-bit are converted) as 8-bit RGB; throws on failure.
Image read_png(const std::string& path);

}  // namespace garcia::render
