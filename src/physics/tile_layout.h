// How a tiled world cuts the arena: an nx x ny lattice of equal rectangles over the map's
// grid, each stepped as its own MuJoCo model (physics/tile_set.h). A robot belongs to the tile
// whose rectangle holds its body origin; a tile also shows, as ghosts, the robots of other
// tiles within `halo` metres of its rectangle. Physics-free, so it is tested on its own.
#pragma once

#include <string>

#include "maps/grid.h"

namespace garcia {

struct TileRect {
  double x0 = 0, y0 = 0;  // south-west corner, metres
  double x1 = 0, y1 = 0;  // north-east corner, metres
};

class TileLayout {
 public:
  // nx x ny tiles over `grid` (each >= 1; throws std::invalid_argument naming the limits).
  TileLayout(const maps::GridSpec& grid, int nx, int ny);
  // One tile for up to `one_model` robots (one mjData of 200 Garcias is about 150 MB); above,
  // the lattice with about `per_tile` robots a tile, tiles as square as the map allows and
  // none narrower than `min_side` metres.
  static TileLayout automatic(const maps::GridSpec& grid, int n, int per_tile = 80, double min_side = 3.0,
                              int one_model = 200);
  // "RxC" (e.g. "4x4", x = columns first) or "auto"; throws std::invalid_argument on bad text.
  static TileLayout parse(const std::string& text, const maps::GridSpec& grid, int n);
  // What parse() says of `text` (for any map), or "" if it takes it.
  static std::string text_error(const std::string& text);

  int nx() const { return nx_; }                     // tiles West to East
  int ny() const { return ny_; }                     // tiles South to North
  int count() const { return nx_ * ny_; }            // tiles in all
  TileRect rect(int t) const;                        // tile t's rectangle (t = iy * nx + ix)
  int tile_of(double x, double y) const;             // the tile holding (x, y), clamped to the map
  double distance(int t, double x, double y) const;  // metres from (x, y) to tile t (0 inside)
  std::string describe() const;                      // e.g. "4 x 4 tiles of 8 x 8 m"

 private:
  maps::GridSpec grid_;  // the map
  int nx_ = 1;     // columns of tiles
  int ny_ = 1;     // rows of tiles
  double x0_ = 0;  // map's west edge
  double y0_ = 0;  // map's south edge
  double w_ = 1;   // tile width, metres
  double h_ = 1;   // tile height, metres
};

}  // namespace garcia
