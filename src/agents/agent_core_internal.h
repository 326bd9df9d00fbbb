// Private parts of AgentCore shared by its two source files (agent_core.cc: messages, timers,
// motion; agent_round.cc: the decision round). Not part of the public API.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "agents/agent_core.h"

namespace garcia::agents {

struct AgentCore::Peer {
  SimNanos first_heard = 0;                          // sim time it was first heard of
  int order = 0;                                     // 0 for the first robot learnt, 1, ...
  std::optional<net::ControlLoc> loc;                // from BEACON|..|LOC or Q|..|LOC
  std::optional<std::vector<net::PrefEntry>> pref;   // last PREF, as parsed off the wire
  std::map<int, std::vector<double>> round_vectors;  // distributed: round -> its vector
};

struct AgentCore::Round {
  DecisionRecord rec;                                // what goes into the result
  SimNanos phase_started = 0;                        // entry into the current waiting phase
  SimNanos next_query = 0;                           // when to ask WHERE / WHAT / nudge again
  std::chrono::steady_clock::time_point wall_begin;  // for decide_wall_ms
  int map_rows = 0, map_cols = 0;                    // snapshot at the start of the decision
  std::vector<net::Cell> targets;                    // snapshot
  net::ControlLoc own;                               // snapshot of own LOC
  std::vector<double> own_row;     // own PREF values as on the wire, by target (kThesisPref: the
                                   // current row as computed, unrounded, as Appendix C keeps it)
  std::set<std::string> excluded;  // left out of this decision
  std::set<std::string> asked_where, asked_what;  // asked at least once (repeats counted)
  std::vector<std::string> rows;                  // matrix row order (self included)
  // distributed allocators
  std::unique_ptr<alloc::DistributedAllocator> dist;
  int current = 0;                               // round being collected
  std::vector<std::vector<double>> own_history;  // own vector per round, as on the wire
  bool done = false;                             // the allocator gave its answer
  std::vector<double> final_outgoing;            // when done: answer to later-round queries
  // motion
  int target = -1;                           // target being driven to
  std::vector<std::uint64_t> behaviour_ids;  // queued behaviours not yet reported
};

// Canonical row order: addresses ascending as 32-bit numbers.
bool address_less(const std::string& a, const std::string& b);
// PREF / XPREF entries as a row by target index if they name each of 0..m-1 exactly once.
std::optional<std::vector<double>> row_by_target(const std::vector<net::PrefEntry>& e, int m);

}  // namespace garcia::agents
