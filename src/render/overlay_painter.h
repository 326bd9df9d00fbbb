// Flat 2-D drawing in pixel coordinates with plain OpenGL on the current context: no
// lighting, texture, blending or depth test, so every covered pixel gets exactly the colour
// asked for (alpha 1). Coordinates as in view_layout.h (u right, v down, continuous).
#pragma once

#include <span>

#include "render/image.h"
#include "render/view_layout.h"

namespace garcia::render {

class OverlayPainter {
 public:
  explicit OverlayPainter(ImageSize size) : size_(size) {}

  void begin() const;        // (re)sets the GL state and the pixel projection
  void color(Rgb8 c) const;  // colour of what is drawn next
  void fill_rect(double u0, double v0, double u1, double v1) const;  // axis-aligned box
  void fill_disc(PixelPoint c, double r) const;                      // filled circle
  void ring(PixelPoint c, double r_in, double r_out) const;          // annulus
  void fill_convex(std::span<const PixelPoint> pts) const;           // convex polygon
  void segment(PixelPoint a, PixelPoint b, double width) const;      // thick straight line
  // Thick polyline with round joins and caps (consecutive duplicate points are fine).
  void polyline(std::span<const PixelPoint> pts, double width) const;

 private:
  ImageSize size_;  // the framebuffer's size in pixels
};

}  // namespace garcia::render
