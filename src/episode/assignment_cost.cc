#include "episode/assignment_cost.h"

#include <cmath>
#include <set>

#include "alloc/cost_matrix.h"
#include "alloc/hungarian.h"
#include "plan/planner.h"
#include "agents/pref_costs.h"
#include "episode/planner_choice.h"
#include "net/message.h"

namespace garcia::episode {

std::vector<std::vector<double>> distance_matrix_m(const Scenario& s, const maps::GridSpec& grid) {
  std::vector<std::vector<double>> m;
  for (const RobotSpec& r : s.robots) {
    std::vector<double> row;
    for (const Cell& t : s.targets) {
      row.push_back(std::hypot(r.cell.row - t.row, r.cell.col - t.col) * grid.square);
    }
    m.push_back(std::move(row));
  }
  return m;
}

std::vector<std::vector<double>> path_matrix_m(const Scenario& s, const maps::GridSpec& grid,
                                               const maps::OccupancyMap* occupancy) {
  const maps::OccupancyMap none;
  const auto planner =
      plan::make_planner(choose_planner(s.planner, occupancy != nullptr ? *occupancy : none,
                                        static_cast<int>(s.robots.size())));
  // As each robot computes its own PREF (agents/pref_costs.h): the map grid, its cell and facing.
  const maps::GridSpec map{grid.rows, grid.cols, grid.square};
  std::vector<std::vector<double>> m;
  for (const RobotSpec& r : s.robots) {
    const auto facing = net::parse_dir(r.facing);
    plan::PlanRequest from;
    from.grid = map;
    from.start = r.cell;
    from.facing = facing ? *facing : net::Dir::kN;
    from.occupancy = occupancy;
    m.push_back(agents::own_costs(agents::kPathCosts, *planner, from, s.targets));
  }
  return m;
}

std::vector<std::vector<double>> cost_matrix_m(const Scenario& s, const maps::GridSpec& grid,
                                               const maps::OccupancyMap* occupancy) {
  return s.allocator.costs == agents::kPathCosts ? path_matrix_m(s, grid, occupancy)
                                                 : distance_matrix_m(s, grid);
}

CostOut assignment_cost(const Scenario& s, const maps::GridSpec& grid,
                        const std::vector<TargetChoice>& assignment,
                        const maps::OccupancyMap* occupancy) {
  const auto rows = cost_matrix_m(s, grid, occupancy);
  CostOut c;
  for (std::size_t i = 0; i < assignment.size() && i < rows.size(); ++i) {
    const TargetChoice& t = assignment[i];
    if (t && *t >= 0 && static_cast<std::size_t>(*t) < s.targets.size()) {
      c.chosen_m += rows[i][static_cast<std::size_t>(*t)];
    }
  }
  const alloc::CostMatrix costs = alloc::CostMatrix::from_rows(rows);
  c.optimal_m = alloc::total_cost(costs, alloc::hungarian_assignment(costs));
  c.gap_m = c.chosen_m - c.optimal_m;
  c.gap_ratio = c.optimal_m > 0 ? c.gap_m / c.optimal_m : 0.0;
  return c;
}

bool no_target_twice(const std::vector<TargetChoice>& assignment) {
  std::set<int> held;
  for (const TargetChoice& t : assignment) {
    if (t && !held.insert(*t).second) return false;
  }
  return true;
}

}  // namespace garcia::episode
