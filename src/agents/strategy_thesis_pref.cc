#include "agents/strategy_thesis_pref.h"

#include <algorithm>

#include "agents/strategy_rounds.h"
#include "core/log.h"

namespace garcia::agents {

namespace {

// The row as Appendix C's SendOwnPrefs writes it: values in target order, keys t<j>.
net::QueryPref thesis_pref(const std::vector<double>& row) {
  net::QueryPref p;
  for (size_t j = 0; j < row.size(); ++j) {
    p.entries.push_back(
        net::PrefEntry{static_cast<float>(row[j]), "t" + std::to_string(j), static_cast<int>(j)});
  }
  return p;
}

}  // namespace

ThesisPrefStrategy::ThesisPrefStrategy(const AgentConfig& config,
                                       const alloc::AllocatorRegistry& registry) {
  // One instance now, so that bad parameters fail here, not in the middle of a round.
  (void)registry.make_distributed(config.allocator, config.allocator_params);
}

std::optional<std::vector<double>> ThesisPrefStrategy::pref_row(
    const std::vector<net::PrefEntry>& pref, int m) const {
  // FillPrefMatrix reads the pairs by position. The listing would take fewer pairs than
  // targets (the rest of its row stays as it was) or crash on more; we wait for a fitting one.
  if (static_cast<int>(pref.size()) != m) return std::nullopt;
  std::vector<double> row;
  for (const auto& e : pref) row.push_back(e.value);
  return row;
}

void ThesisPrefStrategy::round_ended(RobotContext& r) {
  (void)r;
  dist_.reset();
}

void ThesisPrefStrategy::send_prefs(RobotContext& r, SimNanos now) {
  Round& round = r.round();
  int n = 1;
  for (const auto& [addr, peer] : r.peers()) n += round.excluded.count(addr) ? 0 : 1;
  dist_ = r.registry().make_distributed(r.config().allocator, r.config().allocator_params);
  round.own_row = dist_->begin(n, n - 1, r.own_target_costs());
  const net::QueryPref pref = thesis_pref(round.own_row);
  r.set_own_pref(pref);
  for (auto& [addr, peer] : r.peers()) {
    if (!round.excluded.count(addr)) r.send(addr, pref);  // SendOwnPrefs()
  }
  round.rec.prefs_sent_s = to_seconds(now);
  r.set_phase(AgentPhase::kWaitPrefs);
  round.phase_started = now;
  round.next_query = now + 1;  // WHAT at the next tick, as in send_distance_prefs()
}

void ThesisPrefStrategy::decide(RobotContext& r, SimNanos now) {
  Round& round = r.round();
  const std::string& self = r.config().address;
  const int m = static_cast<int>(round.targets.size());
  std::vector<std::pair<int, std::string>> others;
  for (const auto& [addr, peer] : r.peers()) {
    if (!round.excluded.count(addr)) others.emplace_back(peer.order, addr);
  }
  std::sort(others.begin(), others.end());
  round.rows.clear();
  for (const auto& o : others) round.rows.push_back(o.second);
  round.rows.push_back(self);
  round.rec.robots = round.rows;
  round.rec.self_row = static_cast<int>(round.rows.size()) - 1;
  // The matrix has as many rows as robots known now (TaskDecision sizes it here).
  round.own_row =
      dist_->begin(static_cast<int>(round.rows.size()), round.rec.self_row, r.own_target_costs());
  for (const auto& addr : round.rows) {
    round.rec.costs.push_back(addr == self ? round.own_row : *r.peer_row(r.peers().at(addr), m));
    round.rec.heard_s.push_back(to_seconds(addr == self ? now : r.peers().at(addr).last_heard));
    if (r.config().vfc) round.rec.hops.push_back(addr == self ? 0 : r.peers().at(addr).pref_hops);
  }
  current_ = 0;
  r.set_phase(AgentPhase::kRounds);
  round.phase_started = now;
  round.next_query = now + 1;
  advance(r, now);
}

void ThesisPrefStrategy::advance(RobotContext& r, SimNanos now) {
  if (!dist_) return;
  Round& round = r.round();
  const std::string& self = r.config().address;
  const int m = static_cast<int>(round.targets.size());
  std::vector<std::vector<double>> received;
  std::vector<std::string> missing;
  for (const auto& addr : round.rows) {
    if (addr == self) {
      received.push_back(round.own_row);
      continue;
    }
    if (const std::vector<double>* row = r.peer_row(r.peers().at(addr), m)) {
      received.push_back(*row);
    } else {
      missing.push_back(addr);
    }
  }
  if (!missing.empty()) {
    if (now >= round.phase_started + from_seconds(r.config().answer_timeout_s)) {
      r.end_round("failed",
                  "iteration " + std::to_string(current_ + 1) + ": no PREF from " + missing.front(),
                  now);
      return;
    }
    if (now >= round.next_query) {
      for (const auto& addr : missing) {
        ++round.rec.what_repeats;
        r.send(addr, net::QueryWhat{});  // CheckRobotsPrefs()
      }
      round.next_query = now + from_seconds(r.config().query_interval_s);
    }
    return;
  }
  const alloc::Step step = dist_->advance(current_, received);
  round.rec.rounds = current_ + 1;
  round.rec.iterations = current_ + 1;
  // ComputeOwnCoupledSelectionPrefs() sends the new row every iteration, the last one too.
  round.own_row = step.outgoing;
  const net::QueryPref pref = thesis_pref(round.own_row);
  r.set_own_pref(pref);
  for (const auto& addr : round.rows) {
    if (addr == self) continue;
    r.send(addr, pref);
    ++round.rec.messages;
  }
  // ResetAllRobotsPrefs(): every other robot's next row must be a new PREF.
  for (const auto& addr : round.rows) {
    if (addr != self) r.peers().at(addr).set_pref(std::nullopt);
  }
  ++current_;
  if (step.done) {
    finish_distributed(r, step, true, now);
    return;
  }
  round.phase_started = now;
  round.next_query = now + from_seconds(r.config().query_interval_s);
}

}  // namespace garcia::agents
