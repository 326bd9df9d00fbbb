// Where things go in the picture: the map (grid plus a margin for row/column numbers), the
// legend panel on the right, the title strip on top, and the exact world <-> pixel mapping.
// Pixel coordinates are continuous: pixel (i, j) covers [i, i+1) x [j, j+1), j grows down.
#pragma once

#include "render/image.h"
#include "render/path_scene.h"

namespace garcia::render {

struct PixelPoint {
  double u = 0.0;  // column coordinate (grows East/right)
  double v = 0.0;  // row coordinate (grows South/down)
};

struct PixelRect {
  int x = 0;                                 // left column
  int y = 0;                                 // top row
  int width = 0;                             // pixels
  int height = 0;                            // pixels
  bool contains(double u, double v) const {  // true when the point lies inside
    return u >= x && v >= y && u < x + width && v < y + height;
  }
};

// Orthographic top-down mapping: a uniform scale, North up, East right.
struct ViewMapping {
  double pixels_per_metre = 1.0;  // scale
  double world_x0 = 0.0;          // world x seen at column coordinate u = 0
  double world_y0 = 0.0;          // world y seen at row coordinate v = 0

  PixelPoint world_to_pixel(double x, double y) const {  // continuous pixel coordinates
    return {(x - world_x0) * pixels_per_metre, (world_y0 - y) * pixels_per_metre};
  }
  double pixel_to_world_x(double u) const { return world_x0 + u / pixels_per_metre; }  // metres
  double pixel_to_world_y(double v) const { return world_y0 - v / pixels_per_metre; }  // metres
};

struct ViewLayout {
  ImageSize size;        // the whole picture
  ViewMapping view;      // world -> pixel
  PixelRect grid;        // the grid's cells (rounded outward to whole pixels)
  PixelRect legend;      // legend panel at the right or strip at the bottom (empty: none)
  PixelRect title;       // title strip (height 0 when there is no title)
  double margin_px = 0;  // free band around the grid for the row and column numbers
};

// Fits the grid (plus margin_px on every side) into what the legend and title leave free,
// centred, at the largest uniform scale. legend_width_px and title_height_px may be 0. With
// legend_bottom_px > 0 the legend is instead a strip that tall across the bottom (at most
// half of what the title leaves) and legend_width_px is ignored.
ViewLayout compute_layout(ImageSize size, const maps::GridSpec& grid, int legend_width_px,
                          int title_height_px, double margin_px, int legend_bottom_px = 0);

}  // namespace garcia::render
