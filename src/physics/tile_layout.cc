#include "physics/tile_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace garcia {
namespace {

constexpr int kMaxSide = 64;  // tiles per side at most

}  // namespace

TileLayout::TileLayout(const maps::GridSpec& grid, int nx, int ny) : grid_(grid), nx_(nx), ny_(ny) {
  if (nx < 1 || ny < 1 || nx > kMaxSide || ny > kMaxSide) {
    throw std::invalid_argument("tiles must be 1 to " + std::to_string(kMaxSide) +
                                " per side (got " + std::to_string(nx) + " x " +
                                std::to_string(ny) + ")");
  }
  x0_ = grid.origin_x;
  y0_ = grid.origin_y - grid.height();
  w_ = grid.width() / nx;
  h_ = grid.height() / ny;
}

TileLayout TileLayout::automatic(const maps::GridSpec& grid, int n, int per_tile, double min_side,
                                 int one_model) {
  if (n <= std::max(per_tile, one_model) || per_tile < 1) return TileLayout(grid, 1, 1);
  const double want = std::ceil(static_cast<double>(n) / per_tile);
  const double side = std::max(min_side, std::sqrt(grid.width() * grid.height() / want));
  const int nx = std::clamp(static_cast<int>(std::round(grid.width() / side)), 1, kMaxSide);
  const int ny = std::clamp(static_cast<int>(std::round(grid.height() / side)), 1, kMaxSide);
  return TileLayout(grid, nx, ny);
}

TileLayout TileLayout::parse(const std::string& text, const maps::GridSpec& grid, int n) {
  if (text == "auto") return automatic(grid, n);
  int nx = 0, ny = 0;
  char x = 0, tail = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &nx, &x, &ny, &tail) != 3 || x != 'x') {
    if (std::sscanf(text.c_str(), "%d%c", &nx, &tail) == 1 && nx == 1)
      return TileLayout(grid, 1, 1);
    throw std::invalid_argument("tiles '" + text +
                                "' is not COLSxROWS (e.g. 4x4), 1 (one model) or auto");
  }
  return TileLayout(grid, nx, ny);
}

std::string TileLayout::text_error(const std::string& text) {
  try {
    parse(text, maps::GridSpec{}, 1);
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

TileRect TileLayout::rect(int t) const {
  const int ix = t % nx_, iy = t / nx_;
  return TileRect{x0_ + ix * w_, y0_ + iy * h_, x0_ + (ix + 1) * w_, y0_ + (iy + 1) * h_};
}

int TileLayout::tile_of(double x, double y) const {
  const int ix = std::clamp(static_cast<int>(std::floor((x - x0_) / w_)), 0, nx_ - 1);
  const int iy = std::clamp(static_cast<int>(std::floor((y - y0_) / h_)), 0, ny_ - 1);
  return iy * nx_ + ix;
}

double TileLayout::distance(int t, double x, double y) const {
  const TileRect r = rect(t);
  const double dx = std::max({r.x0 - x, 0.0, x - r.x1});
  const double dy = std::max({r.y0 - y, 0.0, y - r.y1});
  return std::hypot(dx, dy);
}

std::string TileLayout::describe() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%d x %d tiles of %.3g x %.3g m", nx_, ny_, w_, h_);
  return buf;
}

}  // namespace garcia
