// What a robot knows during a decision, shared by its core (agents/agent_core.h), its decision
// strategy (agents/decision_strategy.h) and its motion: what it knows of each peer, the state
// of the current round, and the step-by-step motion. Plain data.
#pragma once

#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "agents/agent_config.h"
#include "agents/agent_result.h"
#include "core/sim_time.h"
#include "plan/planner.h"

namespace garcia::agents {

// Where the decision round is.
enum class AgentPhase {
  kIdle,           // waiting for BEGIN (answers queries, beacons)
  kWaitSetup,      // BEGIN seen; waiting for own LOC, a map and targets
  kWaitLocations,  // asking WHERE of robots whose location is unknown
  kWaitPrefs,      // own PREF sent; asking WHAT of robots whose PREF is missing
  kRounds,         // distributed allocator: exchanging XPREF / BID / per-iteration PREF rounds
  kMoving,         // behaviours queued; waiting for the body to be idle
  kStopping,       // STOP flushed the behaviours; waiting for the body to be idle
  kServing,        // on a task of its route: holding the cell for its service time, then on
  kQuit,           // QUIT: the agent is finished
};
const char* phase_name(AgentPhase p);  // "idle", "wait-setup", ...

// The arena's grid with the rows and columns of a round's MAP.
inline maps::GridSpec map_grid(maps::GridSpec g, int rows, int cols) {
  g.rows = rows;
  g.cols = cols;
  return g;
}

// What a robot knows of another robot.
struct Peer {
  SimNanos first_heard = 0;                          // sim time it was first heard of
  SimNanos last_heard = 0;                           // sim time of its last message
  int order = 0;                                     // 0 for the first robot learnt, 1, ...
  std::optional<net::ControlLoc> loc;                // from BEACON|..|LOC or Q|..|LOC
  bool idle = false;     // autonomous: said IDLE since our last round began, no round traffic since
  int idle_rounds = -1;  // autonomous: the round count of its last IDLE (older ones are dropped)
  int pref_hops = 1;          // radio hops its last PREF travelled (1: heard directly; relays)
  SimNanos last_common = -1;  // autonomous: its last message sent to every robot (beacon, IDLE,
                              // DONE): every robot has heard it then, so they agree on silence
  // The last PREF, as parsed off the wire; set and cleared only through set_pref().
  const std::optional<std::vector<net::PrefEntry>>& pref() const { return pref_; }
  void set_pref(std::optional<std::vector<net::PrefEntry>> p) {
    pref_ = std::move(p);
    row_for_ = -1;
  }
  // The row the strategy reads from this PREF for m targets (RobotContext::peer_row), kept
  // until the PREF changes: the round asks for every peer's row after every message, which
  // would otherwise rebuild N rows of m values N times a tick.
  mutable int row_for_ = -1;                        // m the row below is for (-1: none yet)
  mutable std::optional<std::vector<double>> row_;  // the row, or nullopt if it does not fit

 private:
  std::optional<std::vector<net::PrefEntry>> pref_;
};

// Margin added to a task's service time before the robot drives on (or, autonomous, says DONE):
// the mission's ground truth must see it still on the cell when the service time is up.
inline constexpr double kServeMarginS = 0.1;

// The state of the current decision round (the strategy keeps its own beside it).
struct Round {
  DecisionRecord rec;                                // what goes into the result
  SimNanos phase_started = 0;                        // entry into the current waiting phase
  SimNanos next_query = 0;                           // when to ask WHERE / WHAT / nudge again
  std::chrono::steady_clock::time_point wall_begin;  // for decide_wall_ms
  // The assignment is known: its wall time, from this round's BEGIN and on the steady clock.
  void stamp_decided() {
    const auto now = std::chrono::steady_clock::now();
    rec.decide_wall_ms = std::chrono::duration<double, std::milli>(now - wall_begin).count();
    rec.decided_wall_s = std::chrono::duration<double>(now.time_since_epoch()).count();
  }
  int map_rows = 0, map_cols = 0;  // snapshot at the start of the decision
  std::vector<net::Cell> targets;  // snapshot
  net::ControlLoc own;             // snapshot of own LOC
  std::vector<double> own_row;     // own PREF values as on the wire, by target (kThesisPref: the
                                   // current row as computed, unrounded, as Appendix C keeps it)
  std::set<std::string> excluded;  // left out of this decision
  std::set<std::string> asked_where, asked_what;  // asked at least once (repeats counted)
  std::vector<std::string> rows;                  // matrix row order (self included)
  int target = -1;  // the target being driven to (an index into targets)
};

// PREF / XPREF entries as a row by target index if they name each of 0..m-1 exactly once.
std::optional<std::vector<double>> row_by_target(const std::vector<net::PrefEntry>& e, int m);

}  // namespace garcia::agents
