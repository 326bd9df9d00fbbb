#include "render/view_layout.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace garcia::render {

ViewLayout compute_layout(ImageSize size, const maps::GridSpec& grid, int legend_width_px,
                          int title_height_px, double margin_px, int legend_bottom_px) {
  assert(size.width > 0 && size.height > 0 && grid.rows > 0 && grid.cols > 0 && grid.square > 0);
  ViewLayout out;
  out.size = size;
  out.margin_px = margin_px;
  const int title_h = std::clamp(title_height_px, 0, size.height / 4);
  const int legend_h = std::clamp(legend_bottom_px, 0, (size.height - title_h) / 2);
  const int legend_w = legend_h > 0 ? 0 : std::clamp(legend_width_px, 0, size.width / 2);
  out.legend = legend_h > 0
                   ? PixelRect{0, size.height - legend_h, size.width, legend_h}
                   : PixelRect{size.width - legend_w, title_h, legend_w, size.height - title_h};
  out.title = {0, 0, size.width, title_h};

  // The free area for the map, and the scale that fits the grid plus its margins into it.
  const double free_w = std::max(1.0, size.width - legend_w - 2.0 * margin_px);
  const double free_h = std::max(1.0, size.height - title_h - legend_h - 2.0 * margin_px);
  const double ppm = std::min(free_w / grid.width(), free_h / grid.height());
  out.view.pixels_per_metre = ppm;

  // Centre the grid in the free area.
  const double grid_w_px = grid.width() * ppm;
  const double grid_h_px = grid.height() * ppm;
  const double left = (size.width - legend_w - grid_w_px) / 2.0;
  const double top = title_h + (size.height - title_h - legend_h - grid_h_px) / 2.0;
  out.view.world_x0 = grid.origin_x - left / ppm;
  out.view.world_y0 = grid.origin_y + top / ppm;

  const int x0 = static_cast<int>(std::floor(left));
  const int y0 = static_cast<int>(std::floor(top));
  out.grid = {x0, y0, static_cast<int>(std::ceil(left + grid_w_px)) - x0,
              static_cast<int>(std::ceil(top + grid_h_px)) - y0};
  return out;
}

}  // namespace garcia::render
