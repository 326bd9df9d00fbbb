#include "render/hatching.h"

#include <algorithm>
#include <cmath>

namespace garcia::render {

double hatch_spacing_px(double cell_px) {
  return std::max(7.0, std::round(cell_px / 5.0));
}

double hatch_width_px(double cell_px) {
  return std::max(1.5, std::round(cell_px / 35.0));
}

void hatch_rect(const OverlayPainter& p, double u0, double v0, double u1, double v1, double spacing,
                double width) {
  if (!(spacing > 0) || u1 <= u0 || v1 <= v0) return;
  // Inset by half the width so the lines' square ends stay inside the rectangle.
  const double in = width / 2;
  u0 += in, v0 += in, u1 -= in, v1 -= in;
  if (u1 <= u0 || v1 <= v0) return;
  for (double s = std::ceil((u0 + v0) / spacing) * spacing; s <= u1 + v1; s += spacing) {
    // On u + v = s inside the box: u from max(u0, s - v1) to min(u1, s - v0).
    const double a = std::max(u0, s - v1), b = std::min(u1, s - v0);
    if (b <= a) continue;
    p.segment({a, s - a}, {b, s - b}, width);
  }
}

}  // namespace garcia::render
