// AgentCore: the round's common part (docs/protocol.md, "The decision round as this project runs
// it"): the setup snapshot, locations (WHERE), preferences (PREF, WHAT); the decision itself is
// the strategy's (agents/decision_strategy.h).
#include <algorithm>
#include <cmath>

#include "agents/agent_core.h"
#include "agents/pref_costs.h"
#include "core/log.h"

namespace garcia::agents {

bool AgentCore::silent(const Peer& peer, SimNanos now) const {
  // Autonomous: counted from what every robot heard (an answer goes to one robot only), so the
  // whole team finds a robot silent in the same tick and begins its round without it together.
  const SimNanos heard = !config_.autonomous()   ? peer.last_heard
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
  switch (phase_) {
    case AgentPhase::kWaitSetup:
      if (setup_ready()) enter_locations(now);
      if (phase_ == AgentPhase::kWaitLocations) advance_locations(now);
      return;
    case AgentPhase::kWaitLocations:
      advance_locations(now);
      return;
    case AgentPhase::kWaitPrefs:
      advance_prefs(now);
      return;
    case AgentPhase::kRounds:
      strategy_->advance(*this, now);
      return;
    case AgentPhase::kMoving:
    case AgentPhase::kStopping:
      finish_motion(now);
      return;
    case AgentPhase::kServing:
      strategy_->serve(*this, now);
      return;
    case AgentPhase::kIdle:
    case AgentPhase::kQuit:
      return;
  }
}

void AgentCore::advance_locations(SimNanos now) {
  Round& r = *round_;
  const SimNanos timeout = from_seconds(config_.answer_timeout_s);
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
  bool team_ok = team >= config_.expected_robots || now >= r.phase_started + timeout ||
                 !strategy_->waits_for_team();
  if (missing.empty() && team_ok) {
    r.rec.expected_missing = std::max(0, config_.expected_robots - team);
    strategy_->send_prefs(*this, now);
    if (phase_ == AgentPhase::kWaitPrefs) advance(now);
    return;
  }
  if (now >= r.next_query) {
    for (const auto& addr : missing) {
      if (r.asked_where.count(addr)) ++r.rec.where_repeats;
      r.asked_where.insert(addr);
      send_tcp(addr, net::QueryWhere{});
    }
    r.next_query = now + from_seconds(config_.query_interval_s);
  }
}

void AgentCore::advance_prefs(SimNanos now) {
  Round& r = *round_;
  if (prefs_complete(now)) {
    strategy_->decide(*this, now);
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
    r.next_query = now + from_seconds(config_.query_interval_s);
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

}  // namespace garcia::agents
