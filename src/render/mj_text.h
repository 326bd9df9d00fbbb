// Text with MuJoCo's bitmap fonts (mjr_text) in pixel coordinates, plus measuring. Works in
// the off-screen buffer; the fonts are those of mjr_makeContext's font scale.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <string_view>

#include "render/image.h"

namespace garcia::render {

class MjText {
 public:
  MjText(const mjrContext* con, ImageSize size) : con_(con), size_(size) {}

  int width(std::string_view s) const;  // advance of the whole string, pixels
  int height() const;                   // line height, pixels
  // Draws s with its top-left corner at (u, v_top). Characters outside 32..126 show as '?'.
  void draw(std::string_view s, double u, double v_top, Rgb8 c) const;
  // s shortened with "..." so that width() <= max_width (empty when nothing fits).
  std::string fit(std::string_view s, int max_width) const;

 private:
  const mjrContext* con_;  // fonts and character widths (owned by the renderer)
  ImageSize size_;         // framebuffer size, for MuJoCo's relative coordinates
};

}  // namespace garcia::render
