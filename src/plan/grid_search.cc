#include "plan/grid_search.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "maps/compass.h"

namespace garcia::plan {

namespace {
constexpr double kEighth = std::numbers::pi / 4;
}  // namespace

double heading_yaw(int h) {
  return maps::wrap_angle(std::numbers::pi / 2 - h * kEighth);
}

int heading_of(maps::Dir dir) {
  const int h = static_cast<int>(dir);
  return h >= 0 && h < kHeadings ? h : 0;
}

double pivot_between(int a, int b) {
  int k = ((b - a) % kHeadings + kHeadings) % kHeadings;  // clockwise eighths, 0..7
  if (k > 4) k -= kHeadings;                              // -3..4: 4 = half turn
  return k == 4 ? std::numbers::pi : -k * kEighth;        // clockwise is negative
}

double step_metres(int k, double square) {
  return (k % 2 == 1 ? std::sqrt(2.0) : 1.0) * square;
}

double octile_metres(Cell a, Cell b, double square) {
  const int dr = std::abs(a.row - b.row), dc = std::abs(a.col - b.col);
  const int diag = std::min(dr, dc), straight = std::max(dr, dc) - diag;
  return (straight + std::sqrt(2.0) * diag) * square;
}

std::string cell_label(Cell c) {
  return "(" + std::to_string(c.row) + ", " + std::to_string(c.col) + ")";
}

MoveRules::MoveRules(const maps::GridSpec& grid, const maps::OccupancyMap* occupancy,
                     const std::vector<Cell>& avoid)
    : rows_(grid.rows),
      cols_(grid.cols),
      square_(grid.square),
      occupancy_(occupancy),
      avoid_(static_cast<size_t>(grid.rows * grid.cols), 0),
      extra_(static_cast<size_t>(grid.rows * grid.cols), 0) {
  for (const Cell& c : avoid) {
    if (inside(c)) avoid_[static_cast<size_t>(index(c))] = 1;  // off-map entries cannot matter
  }
}

bool MoveRules::free(Cell c) const {
  if (!inside(c)) return false;
  const auto i = static_cast<size_t>(index(c));
  return avoid_[i] == 0 && extra_[i] == 0 && !(occupancy_ && occupancy_->blocked(c));
}

bool MoveRules::can_move(Cell from, int k) const {
  const Cell to{from.row + maps::kMoveDRow[static_cast<size_t>(k)],
                     from.col + maps::kMoveDCol[static_cast<size_t>(k)]};
  if (!free(to)) return false;
  if (occupancy_ && occupancy_->move_blocked(from, k)) return false;
  if (k % 2 == 1) {  // a diagonal brushes past the two orthogonal neighbours it lies between
    if (!free({to.row, from.col}) || !free({from.row, to.col})) return false;
  }
  return true;
}

void MoveRules::block(Cell c) {
  if (inside(c)) extra_[static_cast<size_t>(index(c))] = 1;
}

void MoveRules::unblock(Cell c) {
  if (inside(c)) extra_[static_cast<size_t>(index(c))] = 0;
}

std::string MoveRules::target_problem(Cell t) const {
  if (free(t)) return "";
  if (occupancy_ && occupancy_->blocked(t)) {
    const std::string what = occupancy_->reason(t);
    return what.empty() ? "blocked" : "blocked by '" + what + "'";
  }
  if (avoid_[static_cast<size_t>(index(t))] != 0) return "avoided (seen occupied)";
  return "occupied by a robot";
}

}  // namespace garcia::plan
