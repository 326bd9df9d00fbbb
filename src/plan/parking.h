// Parking off a passage: a robot whose target cell is the only way through for another robot
// (every path of that robot from its start to its target crosses the cell) would, once parked
// there, shut the other out for good. Such a robot first drives to a waiting cell nearby that
// nobody needs to pass, waits there until the others have reported the end of their motion,
// then drives on to its target (AgentCore, agent_motion.cc; docs/motion.md, "Parking").
// Pure graph checks on the move rules of the onboard map: every robot computes the same.
#pragma once

#include <optional>
#include <vector>

#include "plan/grid_search.h"
#include "core/cell.h"
#include "maps/compass.h"

namespace garcia::plan {

// Another robot of the decision: where it started and where the decision sends it.
struct ParkingPeer {
  Cell start;
  Cell target;
};

// True when `target` is reachable from `start` under `rules`, but not once `cell` is blocked
// too (`cell` is a cut between them). False when `cell` is the start or the target itself.
bool must_pass(const MoveRules& rules, Cell start, Cell target, Cell cell);

// True when any of the peers `needing` (indices into `peers`) must pass `c`.
bool must_pass_any(const MoveRules& rules, const std::vector<ParkingPeer>& peers,
                   const std::vector<int>& needing, Cell c);
// The peers (indices into `peers`) that must pass `own_target`.
std::vector<int> peers_needing(const MoveRules& rules, const std::vector<ParkingPeer>& peers,
                               Cell own_target);

// Where to wait: a free cell reachable from `own_start` (possibly `own_start` itself), not
// `own_target`, not a peer's start or target, and not a cell any of `needing` must pass.
// Cells in `their_paths` (where the needing peers are planned to drive) are taken only when
// no other cell qualifies. Nearest to `own_target` in moves, then to `own_start`; ties broken by
// row, then column.
// nullopt if none exists.
std::optional<Cell> waiting_cell(const MoveRules& rules, Cell own_start,
                                      Cell own_target, const std::vector<ParkingPeer>& peers,
                                      const std::vector<int>& needing,
                                      const std::vector<Cell>& their_paths = {});

}  // namespace garcia::plan
