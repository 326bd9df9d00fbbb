// The parts of a decision every canonical strategy shares: the thesis's PREF, the matrix in
// canonical robot order, and rows read off PREF / XPREF entries.
#include "agents/decision_strategy.h"

#include <algorithm>
#include <stdexcept>

#include "alloc/costs.h"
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

net::Body wire_round_trip(const std::string& self, const net::Body& body,
                          const net::FormatOptions& format) {
  // A message too long for 512 bytes goes as parts (PREFC, XPREFC): check the parts reassemble.
  net::ParseResult r = net::parse_wire(net::format_wire(net::Message{self, body}, format));
  if (!r.ok()) {  // a caller bug (e.g. a non-finite value): this round ends "failed"
    throw std::runtime_error("own message does not parse back: " + r.reason);
  }
  return r.message.body;
}

void DecisionStrategy::send_prefs(RobotContext& r, SimNanos now) {
  send_distance_prefs(r, now);
}

std::optional<std::vector<double>> DecisionStrategy::pref_row(
    const std::vector<net::PrefEntry>& pref, int m) const {
  return row_by_target(pref, m);
}

void send_distance_prefs(RobotContext& r, SimNanos now) {
  Round& round = r.round();
  const AgentConfig& config = r.config();
  // DetermineOwnInitialPrefs(): distance (or path cost) to every target plus a random amount
  // below 0.01, sorted ascending, keys t<j>.
  const int m = static_cast<int>(round.targets.size());
  std::vector<double> row = r.own_target_costs();
  if (config.tiebreak) alloc::add_tiebreak(row, r.tiebreak_rng());
  net::QueryPref pref;
  for (int j = 0; j < m; ++j) {
    pref.entries.push_back(net::PrefEntry{static_cast<float>(row[static_cast<size_t>(j)]),
                                          "t" + std::to_string(j), j});
  }
  std::stable_sort(
      pref.entries.begin(), pref.entries.end(),
      [](const net::PrefEntry& a, const net::PrefEntry& b) { return a.value < b.value; });
  // Decide on the values as they appear on the wire: our own go through the codec too.
  net::QueryPref wire =
      std::get<net::QueryPref>(wire_round_trip(config.address, pref, config.format));
  round.own_row = *row_by_target(wire.entries, m);
  r.set_own_pref(wire);
  for (auto& [addr, peer] : r.peers()) {
    if (!round.excluded.count(addr)) r.send(addr, wire);  // SendOwnPrefs()
  }
  round.rec.prefs_sent_s = to_seconds(now);
  r.set_phase(AgentPhase::kWaitPrefs);
  round.phase_started = now;
  // WHAT at the next tick of those whose PREF is not in by then (not now: which PREFs of this
  // tick have arrived yet depends on thread timing; by the next tick all of them have).
  round.next_query = now + 1;
}

alloc::CostMatrix canonical_matrix(RobotContext& r, SimNanos now) {
  Round& round = r.round();
  const std::string& self = r.config().address;
  const int m = static_cast<int>(round.targets.size());
  round.rows.clear();
  round.rows.push_back(self);
  for (auto& [addr, peer] : r.peers()) {
    if (!round.excluded.count(addr)) round.rows.push_back(addr);
  }
  std::sort(round.rows.begin(), round.rows.end(), net::address_less);
  alloc::CostMatrix costs(static_cast<int>(round.rows.size()), m);
  for (size_t i = 0; i < round.rows.size(); ++i) {
    std::vector<double> row = round.rows[i] == self
                                  ? round.own_row
                                  : *row_by_target(*r.peers().at(round.rows[i]).pref(), m);
    if (round.rows[i] == self) round.rec.self_row = static_cast<int>(i);
    round.rec.heard_s.push_back(
        to_seconds(round.rows[i] == self ? now : r.peers().at(round.rows[i]).last_heard));
    if (r.config().vfc) {
      round.rec.hops.push_back(round.rows[i] == self ? 0 : r.peers().at(round.rows[i]).pref_hops);
    }
    for (int j = 0; j < m; ++j) costs.at(static_cast<int>(i), j) = row[static_cast<size_t>(j)];
    round.rec.costs.push_back(row);
  }
  round.rec.robots = round.rows;
  return costs;
}

void act_on_decision(RobotContext& r, const std::string& why_none, SimNanos now) {
  Round& round = r.round();
  round.rec.decided_s = to_seconds(now);
  round.stamp_decided();
  if (round.rec.own_target < 0) {
    r.end_round("no-target", why_none, now);
    return;
  }
  r.drive_to(round.rec.own_target, now);
}

}  // namespace garcia::agents
