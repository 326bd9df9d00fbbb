// Parking off a passage (plan/parking.h): before its first plan, a robot whose target is
// the only way through for another robot of the decision picks a waiting cell nearby, drives
// there, and waits until those robots have reported the end of their motion (a beacon LOC
// other than the cell they started from) or until MotionReaction::hold_max_s has passed.
#include <algorithm>

#include "agents/motion_controller.h"
#include "agents/motion_controller.h"
#include "plan/grid_search.h"
#include "plan/parking.h"
#include "core/log.h"

namespace garcia::agents {

namespace {

constexpr double kHoldPollS = 1.0;  // a wait in place between two looks at the others' LOCs

}  // namespace

void MotionController::choose_parking(int target, SimNanos now) {
  Round& r = *round_;
  MotionState& m = m_;
  const maps::OccupancyMap* occ = config_.occupancy.get();
  if (occ == nullptr || occ->empty() || target < 0) return;
  const maps::GridSpec grid = map_grid(config_.grid, r.map_rows, r.map_cols);
  const net::Cell goal = r.targets.at(static_cast<size_t>(target));
  // The others of this decision that have a target, from where the round found them.
  std::vector<plan::ParkingPeer> peers;
  std::vector<std::string> addresses;
  std::vector<net::Dir> facings;
  for (size_t i = 0; i < r.rec.robots.size() && i < r.rec.assignment.size(); ++i) {
    const std::string& a = r.rec.robots[i];
    const int t = r.rec.assignment[i];
    if (a == config_.address || t < 0 || t >= static_cast<int>(r.targets.size())) continue;
    const auto it = peers_->find(a);
    if (it == peers_->end() || !it->second.loc || !grid.contains(it->second.loc->cell)) continue;
    peers.push_back({it->second.loc->cell, r.targets[static_cast<size_t>(t)]});
    addresses.push_back(a);
    facings.push_back(it->second.loc->dir);
  }
  const plan::MoveRules rules(grid, occ, {});
  const std::vector<int> needing = plan::peers_needing(rules, peers, goal);
  if (needing.empty()) return;
  // Where they will drive, as this robot's own planner would take them (no replans foreseen).
  std::vector<net::Cell> their_paths;
  for (int j : needing) {
    plan::PlanRequest req;
    req.grid = grid;
    req.start = peers[static_cast<size_t>(j)].start;
    req.facing = facings[static_cast<size_t>(j)];
    req.target = peers[static_cast<size_t>(j)].target;
    req.occupancy = occ;
    const plan::Plan p = planner_->plan(req);
    if (p.reachable) their_paths.insert(their_paths.end(), p.cells.begin(), p.cells.end());
  }
  const std::optional<net::Cell> wait =
      plan::waiting_cell(rules, r.own.cell, goal, peers, needing, their_paths);
  std::string who;
  for (int j : needing) who += (who.empty() ? "" : ", ") + addresses[static_cast<size_t>(j)];
  if (!wait) {
    GARCIA_LOG(kInfo, "agent") << config_.address << ": target " << plan::cell_label(goal)
                               << " is the only way through for " << who
                               << ", but no cell to wait on: going straight there";
    return;
  }
  m.waypoint = *wait;
  for (int j : needing) {
    m.hold_for.emplace_back(addresses[static_cast<size_t>(j)], peers[static_cast<size_t>(j)].start);
  }
  m.hold_until = now + from_seconds(config_.reaction.hold_max_s);
  GARCIA_LOG(kInfo, "agent") << config_.address << ": target " << plan::cell_label(goal)
                             << " is the only way through for " << who << ": waits on "
                             << plan::cell_label(*wait) << " until they have passed";
}

bool MotionController::hold_step(SimNanos now) {
  MotionState& m = m_;
  const bool passed = std::all_of(m.hold_for.begin(), m.hold_for.end(), [&](const auto& h) {
    const auto it = peers_->find(h.first);
    return it != peers_->end() && it->second.loc && !(it->second.loc->cell == h.second);
  });
  if (!passed && now < m.hold_until) {
    m.queue.push_back({{BehaviorKind::kWheels, kHoldPollS}, false});
    return true;
  }
  GARCIA_LOG(kInfo, "agent") << config_.address << ": leaves the waiting cell "
                             << plan::cell_label(*m.waypoint)
                             << (passed ? " (the others have passed)" : " (waited long enough)");
  m.waypoint.reset();
  m.hold_for.clear();
  replan(now);  // from the waiting cell to the target
  return false;
}

}  // namespace garcia::agents
