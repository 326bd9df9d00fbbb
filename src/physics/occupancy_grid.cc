#include "physics/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include "physics/obstacle_probe.h"

namespace garcia {

namespace {

using maps::kCompassMoves;
using maps::kMoveDCol;
using maps::kMoveDRow;

// The cell's centre and the disc the chassis may reach around it, as a box.
Box2 reach_box(maps::Point2 p, double r) {
  return {p.x - r, p.y - r, p.x + r, p.y + r};
}

// Does any obstacle's bounding box meet `b`? If not, nothing there needs probing.
bool near_obstacle(const ObstacleProbe& probe, const Box2& b) {
  const auto& bounds = probe.obstacle_bounds();
  return std::any_of(bounds.begin(), bounds.end(), [&](const Box2& o) { return o.intersects(b); });
}

// World yaw of compass move k: N is +pi/2, each step of k turns 45 degrees clockwise.
double move_yaw(int k) {
  return std::numbers::pi / 2 - k * std::numbers::pi / 4;
}

void check_options(const OccupancyOptions& o) {
  if (!(o.margin_m >= 0 && o.margin_m <= 1)) {
    throw std::invalid_argument("occupancy: margin must be in [0, 1] m");
  }
  if (!(o.heading_step_deg >= 1 && o.heading_step_deg <= 90)) {
    throw std::invalid_argument("occupancy: heading step must be in [1, 90] degrees");
  }
  if (!(o.sweep_step_m >= 0.001 && o.sweep_step_m <= 0.25)) {
    throw std::invalid_argument("occupancy: sweep step must be in [0.001, 0.25] m");
  }
  if (!(o.floor_probe_m > 0 && o.floor_probe_m <= 1)) {
    throw std::invalid_argument("occupancy: floor probe must be in (0, 1] m");
  }
}

}  // namespace

maps::OccupancyMap build_occupancy(const Scene& scene, int robot,
                                     const OccupancyOptions& options) {
  check_options(options);
  ObstacleProbe probe(scene, robot);
  const maps::GridSpec& g = scene.grid;
  const double reach = probe.chassis_reach_m() + options.margin_m;
  maps::OccupancyMap map;
  map.rows = g.rows;
  map.cols = g.cols;
  const auto n = static_cast<std::size_t>(g.rows * g.cols);
  map.cells.assign(n, 0);
  map.moves.assign(n * maps::kCompassMoves, 0);
  map.why.assign(n, "");
  const int headings = static_cast<int>(std::ceil(360.0 / options.heading_step_deg - 1e-9));

  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const auto i = static_cast<std::size_t>(r * g.cols + c);
      const maps::Point2 p = g.cell_center(r, c);
      if (!probe.ground_below(p.x, p.y, g.surface_z + options.floor_probe_m,
                              2 * options.floor_probe_m)) {
        map.cells[i] = 1;
        map.why[i] = "no floor";
        continue;
      }
      if (!near_obstacle(probe, reach_box(p, reach))) continue;
      std::set<int> by;  // every obstacle some heading comes near, in id order
      for (int h = 0; h < headings; ++h) {
        const double yaw = h * 2 * std::numbers::pi / headings;
        for (const int geom : probe.within({p.x, p.y, yaw}, options.margin_m)) by.insert(geom);
      }
      if (by.empty()) continue;
      map.cells[i] = 1;
      for (const int geom : by) map.why[i] += (map.why[i].empty() ? "" : ", ") + probe.label(geom);
    }
  }

  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const auto i = static_cast<std::size_t>(r * g.cols + c);
      const maps::Point2 a = g.cell_center(r, c);
      for (int k = 0; k < maps::kCompassMoves; ++k) {
        const int r2 = r + maps::kMoveDRow[static_cast<std::size_t>(k)];
        const int c2 = c + maps::kMoveDCol[static_cast<std::size_t>(k)];
        std::uint8_t& blocked = map.moves[i * maps::kCompassMoves + static_cast<std::size_t>(k)];
        if (!g.contains(r2, c2) || map.cells[i] != 0 ||
            map.cells[static_cast<std::size_t>(r2 * g.cols + c2)] != 0) {
          blocked = 1;
          continue;
        }
        const maps::Point2 b = g.cell_center(r2, c2);
        const Box2 swept{std::min(a.x, b.x) - reach, std::min(a.y, b.y) - reach,
                         std::max(a.x, b.x) + reach, std::max(a.y, b.y) + reach};
        if (!near_obstacle(probe, swept)) continue;
        const double length = std::hypot(b.x - a.x, b.y - a.y);
        const int steps = std::max(1, static_cast<int>(std::ceil(length / options.sweep_step_m)));
        for (int s = 1; s < steps && blocked == 0; ++s) {  // the ends were probed as cells
          const double t = static_cast<double>(s) / steps;
          const Pose2 pose{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), move_yaw(k)};
          blocked = probe.within(pose, options.margin_m).empty() ? 0 : 1;
        }
      }
    }
  }
  return map;
}

}  // namespace garcia
