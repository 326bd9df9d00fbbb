#include "plan/planner.h"

#include <cmath>
#include <stdexcept>

#include "plan/astar_planner.h"
#include "plan/direct_planner.h"
#include "plan/prioritized_planner.h"
#include "plan/thesis_grid_planner.h"

namespace garcia::plan {

namespace {
bool on_grid(const maps::GridSpec& g, const Cell& c) {
  return c.row >= 0 && c.row < g.rows && c.col >= 0 && c.col < g.cols;
}
std::string cell_text(const Cell& c) {
  return std::to_string(c.row) + "," + std::to_string(c.col);
}
}  // namespace

std::vector<PlannerInfo> planner_list() {
  return {
      {kThesisGridName,
       "Appendix C's grid moves; faces North before and pivots back to North after (thesis)"},
      {"direct", "turn toward the target from the robot's facing and drive straight"},
      {"astar", "shortest route on the occupancy map from the robot's real heading; reacts"},
      {"prioritized", "astar routes coordinated in time across the team (from LOC facings)"},
      {kThesisGridNoPivotName,
       "thesis-grid without the North convention: from the robot's facing, no final pivot"},
  };
}

std::vector<std::string> planner_names() {
  std::vector<std::string> out;
  for (const PlannerInfo& p : planner_list()) out.push_back(p.name);
  return out;
}

std::unique_ptr<Planner> make_planner(std::string_view name) {
  if (name == kThesisGridName) return std::make_unique<ThesisGridPlanner>();
  if (name == kThesisGridNoPivotName) return std::make_unique<ThesisGridPlanner>(false);
  if (name == "direct") return std::make_unique<DirectPlanner>();
  if (name == "astar") return std::make_unique<AStarPlanner>();
  if (name == "prioritized") return std::make_unique<PrioritizedPlanner>();
  std::string known;
  for (const auto& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown planner '" + std::string(name) +
                              "'; choose one of: " + known);
}

double path_cost_m(const Plan& plan) {
  double m = 0;
  for (const MotionStep& s : plan.steps) {
    if (s.kind == BehaviorKind::kMove) m += std::abs(s.value);
    if (s.kind == BehaviorKind::kPivot) m += kPivotMetresPerRadian * std::abs(s.value);
  }
  return m;
}

std::vector<Plan> Planner::plan_team(const TeamPlanRequest& t) const {
  std::vector<Plan> out;
  out.reserve(t.members.size());
  for (const TeamMember& m : t.members) {
    if (m.target < 0 || m.target >= static_cast<int>(t.targets.size())) {
      Plan stay;
      stay.cells.push_back(m.start);
      out.push_back(stay);
      continue;
    }
    PlanRequest r;
    r.grid = t.grid;
    r.start = m.start;
    r.facing = m.facing;
    r.target = t.targets[static_cast<size_t>(m.target)];
    r.start_yaw = m.start_yaw;
    r.occupancy = t.occupancy;
    out.push_back(plan(r));
  }
  return out;
}

void validate_request(const PlanRequest& r) {
  const maps::GridSpec& g = r.grid;
  if (g.rows < 1 || g.cols < 1 || g.rows > maps::kMaxRowsCols || g.cols > maps::kMaxRowsCols) {
    throw std::invalid_argument("planner: the map must be 1..100 x 1..100 (got " +
                                std::to_string(g.rows) + " x " + std::to_string(g.cols) +
                                "); send a MAP first");
  }
  if (!(g.square > 0)) {
    throw std::invalid_argument("planner: the square size must be > 0 m");
  }
  if (!on_grid(g, r.start)) {
    throw std::invalid_argument("planner: start cell " + cell_text(r.start) + " is outside the " +
                                std::to_string(g.rows) + " x " + std::to_string(g.cols) + " map");
  }
  if (!on_grid(g, r.target)) {
    throw std::invalid_argument("planner: target cell " + cell_text(r.target) + " is outside the " +
                                std::to_string(g.rows) + " x " + std::to_string(g.cols) + " map");
  }
}

}  // namespace garcia::plan
