#include "plan/parking.h"

#include <algorithm>
#include <deque>
#include <utility>

namespace garcia::plan {

namespace {

// Moves from `from` over the move rules (-1: not reached), with `cut` (if any) blocked.
std::vector<int> hops_from(const MoveRules& rules, Cell from,
                           std::optional<Cell> cut = std::nullopt) {
  std::vector<int> hops(static_cast<size_t>(rules.cells()), -1);
  if (!rules.inside(from)) return hops;
  std::deque<Cell> open{from};
  hops[static_cast<size_t>(rules.index(from))] = 0;
  while (!open.empty()) {
    const Cell c = open.front();
    open.pop_front();
    for (int k = 0; k < maps::kCompassMoves; ++k) {
      const Cell n{c.row + maps::kMoveDRow[static_cast<size_t>(k)],
                        c.col + maps::kMoveDCol[static_cast<size_t>(k)]};
      if (!rules.inside(n) || (cut && n == *cut) || !rules.can_move(c, k)) continue;
      int& h = hops[static_cast<size_t>(rules.index(n))];
      if (h >= 0) continue;
      h = hops[static_cast<size_t>(rules.index(c))] + 1;
      open.push_back(n);
    }
  }
  return hops;
}

bool reaches(const MoveRules& rules, Cell from, Cell to,
             std::optional<Cell> cut = std::nullopt) {
  if (!rules.inside(from) || !rules.inside(to)) return false;
  return hops_from(rules, from, cut)[static_cast<size_t>(rules.index(to))] >= 0;
}

}  // namespace

bool must_pass_any(const MoveRules& rules, const std::vector<ParkingPeer>& peers,
                   const std::vector<int>& needing, Cell c) {
  return std::any_of(needing.begin(), needing.end(), [&](int j) {
    const ParkingPeer& p = peers[static_cast<size_t>(j)];
    return must_pass(rules, p.start, p.target, c);
  });
}

bool must_pass(const MoveRules& rules, Cell start, Cell target, Cell cell) {
  if (cell == start || cell == target || !rules.inside(cell)) return false;
  return reaches(rules, start, target) && !reaches(rules, start, target, cell);
}

std::vector<int> peers_needing(const MoveRules& rules, const std::vector<ParkingPeer>& peers,
                               Cell own_target) {
  std::vector<int> out;
  for (size_t i = 0; i < peers.size(); ++i) {
    if (must_pass(rules, peers[i].start, peers[i].target, own_target)) {
      out.push_back(static_cast<int>(i));
    }
  }
  return out;
}

std::optional<Cell> waiting_cell(const MoveRules& rules, Cell own_start,
                                      Cell own_target, const std::vector<ParkingPeer>& peers,
                                      const std::vector<int>& needing,
                                      const std::vector<Cell>& their_paths) {
  if (!rules.inside(own_start) || !rules.inside(own_target)) return std::nullopt;
  const std::vector<int> from_start = hops_from(rules, own_start);
  const std::vector<int> to_target = hops_from(rules, own_target);  // moves are symmetric
  std::optional<Cell> best, fallback;
  int best_hops = 0, best_from = 0, fallback_hops = 0, fallback_from = 0;
  for (int i = 0; i < rules.cells(); ++i) {
    const Cell c = rules.cell(i);
    const int h = to_target[static_cast<size_t>(i)];
    if (from_start[static_cast<size_t>(i)] < 0 || h <= 0) continue;  // unreachable or the target
    const int from = from_start[static_cast<size_t>(i)];
    // Nearest to the target, then to the robot; cells come row-major: the first of equals stays.
    if (best && std::pair(h, from) >= std::pair(best_hops, best_from)) continue;
    const bool someone_there = std::any_of(peers.begin(), peers.end(), [&](const ParkingPeer& p) {
      return p.start == c || p.target == c;
    });
    if (someone_there) continue;
    if (must_pass_any(rules, peers, needing, c)) continue;
    const bool on_path = std::find(their_paths.begin(), their_paths.end(), c) != their_paths.end();
    if (on_path) {  // the first cell on their paths is kept apart: taken only if nothing else is
      if (!fallback || std::pair(h, from) < std::pair(fallback_hops, fallback_from)) {
        fallback = c;
        fallback_hops = h;
        fallback_from = from;
      }
      continue;
    }
    best = c;
    best_hops = h;
    best_from = from;
  }
  return best ? best : fallback;
}

}  // namespace garcia::plan
