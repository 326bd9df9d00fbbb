// An 8-bit RGB image stored top row first (row 0 is the top of the picture, as in PNG).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace garcia::render {

using Rgb8 = std::array<std::uint8_t, 3>;  // one pixel: red, green, blue

struct ImageSize {
  int width = 0;   // pixels
  int height = 0;  // pixels
  bool operator==(const ImageSize&) const = default;
};

struct Image {
  int width = 0;                  // pixels
  int height = 0;                 // pixels
  std::vector<std::uint8_t> rgb;  // width*height*3 bytes, row-major, top row first

  Rgb8 at(int x, int y) const;  // pixel at column x, row y (asserts in range)
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  bool operator==(const Image&) const = default;
};

}  // namespace garcia::render
