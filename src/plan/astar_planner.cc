#include "plan/astar_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

#include "maps/compass.h"

namespace garcia::plan {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEighthPivotM = kPivotMetresPerRadian * std::numbers::pi / 4;

// An open-list entry; the queue pops the lowest f, then the highest g (the deepest), then the
// lowest state number: a total order, so the result depends on the input alone.
struct Open {
  double f, g;
  int state;  // cell index * 8 + heading
};
struct Later {
  bool operator()(const Open& a, const Open& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;
    return a.state > b.state;
  }
};

// Turns the chain of states (start first) into merged steps and the cells passed.
Plan build(const PlanRequest& r, const MoveRules& rules, const std::vector<int>& chain,
           double start_yaw) {
  Plan out;
  out.cells.push_back(r.start);
  double yaw = start_yaw, pending_pivot = 0;
  int run = 0, run_heading = -1;
  auto flush_run = [&] {
    if (run > 0)
      out.steps.push_back({BehaviorKind::kMove, run * step_metres(run_heading, rules.square())});
    run = 0;
  };
  auto flush_pivot = [&] {
    if (std::abs(pending_pivot) > 1e-12) out.steps.push_back({BehaviorKind::kPivot, pending_pivot});
    pending_pivot = 0;
  };
  // The first state's heading is reached by one exact pivot from the real yaw.
  const int h0 = chain.front() % kHeadings;
  pending_pivot = maps::wrap_angle(heading_yaw(h0) - start_yaw);
  yaw += pending_pivot;
  for (size_t i = 1; i < chain.size(); ++i) {
    const int a = chain[i - 1], b = chain[i];
    const int ha = a % kHeadings, hb = b % kHeadings;
    if (a / kHeadings == b / kHeadings) {  // a pivot of 45 degrees
      flush_run();
      const double turn = pivot_between(ha, hb);
      pending_pivot += turn;
      yaw += turn;
    } else {  // one cell forward
      flush_pivot();
      if (run > 0 && run_heading != hb) flush_run();
      run_heading = hb;
      ++run;
      out.cells.push_back(rules.cell(b / kHeadings));
    }
  }
  flush_run();
  flush_pivot();
  out.end_yaw = maps::wrap_angle(yaw);
  return out;
}

}  // namespace

Plan astar_plan(const PlanRequest& r, const MoveRules& rules) {
  const double start_yaw = r.start_yaw ? *r.start_yaw : maps::dir_to_yaw(r.facing);
  Plan out;
  if (r.start == r.target) {  // already there: no steps, not even a pivot to a compass point
    out.cells.push_back(r.start);
    out.end_yaw = maps::wrap_angle(start_yaw);
    return out;
  }
  const std::string no_path = "no path from " + cell_label(r.start) + " to " + cell_label(r.target);
  auto unreachable = [&](const std::string& why) {
    Plan p;
    p.reachable = false;
    p.why = no_path + ": " + why;
    p.cells.push_back(r.start);
    p.end_yaw = maps::wrap_angle(start_yaw);
    return p;
  };
  if (const std::string problem = rules.target_problem(r.target); !problem.empty()) {
    return unreachable("target cell is " + problem);
  }
  const size_t states = static_cast<size_t>(rules.cells()) * kHeadings;
  std::vector<double> g(states, kInf);
  std::vector<int> parent(states, -1);
  std::vector<std::uint8_t> closed(states, 0);
  std::priority_queue<Open, std::vector<Open>, Later> open;
  const int start = rules.index(r.start);
  const double h_start = octile_metres(r.start, r.target, rules.square());
  for (int h = 0; h < kHeadings; ++h) {  // the first pivot: from the real yaw to heading h
    const int s = start * kHeadings + h;
    g[static_cast<size_t>(s)] =
        kPivotMetresPerRadian * std::abs(maps::wrap_angle(heading_yaw(h) - start_yaw));
    open.push({g[static_cast<size_t>(s)] + h_start, g[static_cast<size_t>(s)], s});
  }
  const int goal_cell = rules.index(r.target);
  int goal = -1;
  auto relax = [&](int from, int to, double cost, Cell to_cell) {
    const double ng = g[static_cast<size_t>(from)] + cost;
    if (ng < g[static_cast<size_t>(to)]) {
      g[static_cast<size_t>(to)] = ng;
      parent[static_cast<size_t>(to)] = from;
      open.push({ng + octile_metres(to_cell, r.target, rules.square()), ng, to});
    }
  };
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    if (closed[static_cast<size_t>(top.state)] != 0) continue;
    closed[static_cast<size_t>(top.state)] = 1;
    const int ci = top.state / kHeadings, h = top.state % kHeadings;
    if (ci == goal_cell) {
      goal = top.state;
      break;
    }
    const Cell c = rules.cell(ci);
    relax(top.state, ci * kHeadings + (h + 1) % kHeadings, kEighthPivotM, c);
    relax(top.state, ci * kHeadings + (h + kHeadings - 1) % kHeadings, kEighthPivotM, c);
    if (rules.can_move(c, h)) {
      const Cell n{c.row + maps::kMoveDRow[static_cast<size_t>(h)],
                        c.col + maps::kMoveDCol[static_cast<size_t>(h)]};
      relax(top.state, rules.index(n) * kHeadings + h, step_metres(h, rules.square()), n);
    }
  }
  if (goal < 0) return unreachable("every route is blocked");
  std::vector<int> chain;
  for (int s = goal; s >= 0; s = parent[static_cast<size_t>(s)]) chain.push_back(s);
  std::reverse(chain.begin(), chain.end());
  return build(r, rules, chain, start_yaw);
}

Plan AStarPlanner::plan(const PlanRequest& r) const {
  validate_request(r);
  return astar_plan(r, MoveRules(r.grid, r.occupancy, r.avoid));
}

}  // namespace garcia::plan
