// AgentCore: the decision round (docs/protocol.md, "The decision round as this project runs it"):
// locations, preferences, the matrix in canonical order, the allocator (centralized or in
// synchronous rounds).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agents/agent_core_internal.h"
#include "alloc/costs.h"
#include "agents/pref_costs.h"
#include "core/log.h"
#include "net/address.h"
#include "net/chunking.h"

namespace garcia::agents {

std::optional<std::vector<double>> row_by_target(const std::vector<net::PrefEntry>& e, int m) {
  if (static_cast<int>(e.size()) != m) return std::nullopt;
  std::vector<double> row(static_cast<size_t>(m), 0.0);
  std::vector<bool> seen(static_cast<size_t>(m), false);
  for (const auto& entry : e) {
    if (entry.target < 0 || entry.target >= m || seen[static_cast<size_t>(entry.target)]) {
      return std::nullopt;
    }
    seen[static_cast<size_t>(entry.target)] = true;
    row[static_cast<size_t>(entry.target)] = entry.value;
  }
  return row;
}

namespace {

// The body as it comes back through the codec (what every receiver will see).
net::Body round_trip(const std::string& self, const net::Body& body,
                     const net::FormatOptions& format) {
  // A PREF too long for 512 bytes goes as PREFC parts: check the parts reassemble.
  net::ParseResult r = net::parse_wire(net::format_wire(net::Message{self, body}, format));
  if (!r.ok()) {  // a caller bug (e.g. a non-finite value): this round ends "failed"
    throw std::runtime_error("own message does not parse back: " + r.reason);
  }
  return r.message.body;
}

}  // namespace

bool AgentCore::silent(const Peer& peer, SimNanos now) const {
  // Autonomous: counted from what every robot heard (an answer goes to one robot only), so the
  // whole team finds a robot silent in the same tick and begins its round without it together.
  const SimNanos heard = !config_.autonomous     ? peer.last_heard
                         : peer.last_common >= 0 ? peer.last_common
                                                 : peer.first_heard;
  return config_.drop_silent_s > 0 && now >= heard + from_seconds(config_.drop_silent_s);
}

bool AgentCore::setup_ready() const {
  return loc_ && loc_->cell.row != net::kUnsetCell && map_rows_ > 0 && map_cols_ > 0 &&
         !targets_.empty();
}

void AgentCore::advance(SimNanos now) {
  if (!round_) return;
  Round& r = *round_;
  const SimNanos timeout = from_seconds(config_.answer_timeout_s);
  const SimNanos interval = from_seconds(config_.query_interval_s);
  switch (phase_) {
    case AgentPhase::kWaitSetup:
      if (setup_ready()) enter_locations(now);
      if (phase_ != AgentPhase::kWaitLocations) return;
      [[fallthrough]];
    case AgentPhase::kWaitLocations: {
      // CheckRobotsLocs(): WHERE of every robot whose location is unknown, until all are known.
      std::vector<std::string> missing;
      for (auto& [addr, peer] : peers_) {
        if (!r.excluded.count(addr) && silent(peer, now)) {
          r.excluded.insert(addr);
          r.rec.excluded.push_back({addr, "silent"});
          continue;
        }
        if (r.excluded.count(addr) || peer.loc) continue;
        if (now >= std::max(r.phase_started, peer.first_heard) + timeout) {
          r.excluded.insert(addr);
          r.rec.excluded.push_back({addr, "no LOC answer"});
          continue;
        }
        missing.push_back(addr);
      }
      int team = 1 + static_cast<int>(peers_.size() - r.excluded.size());
      // Dropping silent robots: every robot heard of counts toward the team size (a failed
      // one has been heard; waiting for it would hold every round for the answer timeout).
      if (config_.drop_silent_s > 0) team = 1 + static_cast<int>(peers_.size());
      bool team_ok = team >= config_.expected_robots || now >= r.phase_started + timeout;
      if (missing.empty() && team_ok) {
        r.rec.expected_missing = std::max(0, config_.expected_robots - team);
        enter_prefs(now);
        if (phase_ == AgentPhase::kWaitPrefs) advance(now);
        return;
      }
      if (now >= r.next_query) {
        for (const auto& addr : missing) {
          if (r.asked_where.count(addr)) ++r.rec.where_repeats;
          r.asked_where.insert(addr);
          send_tcp(addr, net::QueryWhere{});
        }
        r.next_query = now + interval;
      }
      return;
    }
    case AgentPhase::kWaitPrefs:
      if (prefs_complete(now)) {
        decide(now);
        return;
      }
      if (now >= r.next_query) {
        for (auto& [addr, peer] : peers_) {
          if (!r.excluded.count(addr) && !peer_row(peer, static_cast<int>(r.targets.size()))) {
            if (r.asked_what.count(addr)) ++r.rec.what_repeats;
            r.asked_what.insert(addr);
            send_tcp(addr, net::QueryWhat{});  // CheckRobotsPrefs()
          }
        }
        r.next_query = now + interval;
      }
      return;
    case AgentPhase::kRounds:
      if (wire_ == alloc::WireFormat::kThesisPref) {
        try_thesis_iteration(now);
      } else {
        try_advance_rounds(now);
      }
      return;
    case AgentPhase::kMoving:
    case AgentPhase::kStopping:
      finish_motion(now);
      return;
    case AgentPhase::kServing:
      serve_on(now);
      return;
    case AgentPhase::kIdle:
    case AgentPhase::kQuit:
      return;
  }
}

void AgentCore::enter_locations(SimNanos now) {
  Round& r = *round_;
  // Data are copied at the start of a decision; changes count at the next one.
  last_setup_ = current_setup();  // a BEGIN repeating this setup soon is a re-send
  r.map_rows = map_rows_;
  r.map_cols = map_cols_;
  r.targets = targets_;
  r.own = *loc_;
  r.rec.targets = targets_;
  maps::GridSpec map = config_.grid;
  map.rows = r.map_rows;
  map.cols = r.map_cols;
  bool inside = map.contains(r.own.cell.row, r.own.cell.col);
  for (const auto& t : r.targets) inside = inside && map.contains(t.row, t.col);
  if (!inside) {
    end_round("failed",
              "own location or a target lies outside the " + std::to_string(r.map_rows) + " x " +
                  std::to_string(r.map_cols) + " map",
              now);
    return;
  }
  phase_ = AgentPhase::kWaitLocations;
  r.phase_started = now;
  // First WHERE at the next tick, not now: in lockstep every message sent during this tick is
  // handled before the next one, so whom we ask cannot depend on thread timing.
  r.next_query = now + 1;
}

std::vector<double> AgentCore::own_target_costs() const {
  const Round& r = *round_;
  plan::PlanRequest from;
  from.grid = maps::GridSpec{r.map_rows, r.map_cols, config_.grid.square};
  from.start = r.own.cell;
  from.facing = r.own.dir;
  // The onboard map, when it is of the map the host announced (an external host may differ).
  const maps::OccupancyMap* map = config_.occupancy.get();
  if (map != nullptr && map->rows == r.map_rows && map->cols == r.map_cols) from.occupancy = map;
  return own_costs(config_.costs, *planner_, from, r.targets);
}

void AgentCore::enter_prefs(SimNanos now) {
  if (distributed_ && wire_ == alloc::WireFormat::kThesisPref) {
    enter_thesis_prefs(now);
    return;
  }
  Round& r = *round_;
  // DetermineOwnInitialPrefs(): distance (or path cost) to every target plus a random amount
  // below 0.01, sorted ascending, keys t<j>.
  const int m = static_cast<int>(r.targets.size());
  std::vector<double> row = own_target_costs();
  if (config_.tiebreak) alloc::add_tiebreak(row, tiebreak_rng_);
  net::QueryPref pref;
  for (int j = 0; j < m; ++j) {
    pref.entries.push_back(net::PrefEntry{static_cast<float>(row[static_cast<size_t>(j)]),
                                          "t" + std::to_string(j), j});
  }
  std::stable_sort(
      pref.entries.begin(), pref.entries.end(),
      [](const net::PrefEntry& a, const net::PrefEntry& b) { return a.value < b.value; });
  // Decide on the values as they appear on the wire: our own go through the codec too.
  net::QueryPref wire = std::get<net::QueryPref>(round_trip(config_.address, pref, config_.format));
  r.own_row = *row_by_target(wire.entries, m);
  own_pref_ = wire;
  for (auto& [addr, peer] : peers_) {
    if (!r.excluded.count(addr)) send_tcp(addr, wire);  // SendOwnPrefs()
  }
  r.rec.prefs_sent_s = to_seconds(now);
  phase_ = AgentPhase::kWaitPrefs;
  r.phase_started = now;
  // WHAT at the next tick of those whose PREF is not in by then (not now: which PREFs of this
  // tick have arrived yet depends on thread timing; by the next tick all of them have).
  r.next_query = now + 1;
}

bool AgentCore::prefs_complete(SimNanos now) {
  Round& r = *round_;
  const SimNanos timeout = from_seconds(config_.answer_timeout_s);
  const int m = static_cast<int>(r.targets.size());
  bool complete = true;
  for (auto& [addr, peer] : peers_) {
    if (r.excluded.count(addr)) continue;
    if (peer_row(peer, m)) continue;
    if (silent(peer, now)) {
      r.excluded.insert(addr);
      r.rec.excluded.push_back({addr, "silent"});
      continue;
    }
    if (now >= std::max(r.phase_started, peer.first_heard) + timeout) {
      r.excluded.insert(addr);
      r.rec.excluded.push_back(
          {addr, peer.pref() ? "PREF does not match the " + std::to_string(m) + " targets"
                             : "no PREF answer"});
      continue;
    }
    complete = false;
  }
  return complete;
}

void AgentCore::decide(SimNanos now) {
  if (distributed_ && wire_ == alloc::WireFormat::kThesisPref) {
    decide_thesis(now);
    return;
  }
  Round& r = *round_;
  const int m = static_cast<int>(r.targets.size());
  r.rows.clear();
  r.rows.push_back(config_.address);
  for (auto& [addr, peer] : peers_) {
    if (!r.excluded.count(addr)) r.rows.push_back(addr);
  }
  std::sort(r.rows.begin(), r.rows.end(), net::address_less);
  alloc::CostMatrix costs(static_cast<int>(r.rows.size()), m);
  for (size_t i = 0; i < r.rows.size(); ++i) {
    std::vector<double> row =
        r.rows[i] == config_.address ? r.own_row : *row_by_target(*peers_.at(r.rows[i]).pref(), m);
    if (r.rows[i] == config_.address) r.rec.self_row = static_cast<int>(i);
    r.rec.heard_s.push_back(
        to_seconds(r.rows[i] == config_.address ? now : peers_.at(r.rows[i]).last_heard));
    for (int j = 0; j < m; ++j) costs.at(static_cast<int>(i), j) = row[static_cast<size_t>(j)];
    r.rec.costs.push_back(row);
  }
  r.rec.robots = r.rows;
  if (!distributed_ && config_.routes) {
    decide_routes(costs, now);
    return;
  }
  if (!distributed_) {
    auto solver = registry_.make(config_.allocator, config_.allocator_params);
    alloc::Solution s = solver->solve(costs);
    r.rec.assignment = s.assignment;
    r.rec.rounds = s.rounds;
    r.rec.iterations = s.iterations;
    r.rec.messages = s.messages;
    r.rec.converged = s.converged;
    r.rec.own_target = s.assignment.at(static_cast<size_t>(r.rec.self_row));
    r.rec.decided_s = to_seconds(now);
    r.stamp_decided();
    if (r.rec.own_target < 0) {
      end_round("no-target", "the allocator gave this robot no target", now);
      return;
    }
    start_motion(r.rec.own_target, now);
    return;
  }
  r.dist = registry_.make_distributed(config_.allocator, config_.allocator_params);
  std::vector<double> v0 =
      r.dist->begin(static_cast<int>(r.rows.size()), r.rec.self_row, r.own_row);
  r.current = 0;
  r.own_history.push_back(wire_round_trip(0, v0));
  for (const auto& addr : r.rows) {
    if (addr != config_.address) publish_round_vector(0, r.own_history[0], addr);
  }
  phase_ = AgentPhase::kRounds;
  r.phase_started = now;
  r.next_query = now + from_seconds(config_.query_interval_s);
  try_advance_rounds(now);
}

}  // namespace garcia::agents
