// AgentCore: a distributed allocator that speaks Appendix C's own exchange
// (alloc::WireFormat::kThesisPref, docs/protocol.md "Coupled selection as Appendix C sends it"),
// so that this project's robots and the thesis's AppServer can decide in one team:
//  - the initial PREF carries the allocator's round-0 vector (1 - d/d_max), in target order,
//    keys t<j>, no tie-break (DetermineOwnPrefs, SendOwnPrefs);
//  - the matrix rows are the other robots in the order this robot learnt them, itself last
//    (FillPrefMatrix); received values are taken by position (the t<j> keys are not read);
//  - every iteration: advance() on the matrix, a plain PREF with the new row to every robot
//    (ComputeOwnCoupledSelectionPrefs), the others' rows forgotten (ResetAllRobotsPrefs), then
//    WHAT every query_interval_s of each robot whose new PREF has not come (CheckRobotsPrefs);
//  - WHAT is answered with the current row, as the listing answers with its prefs.
// The own row is kept as computed, not as the wire rounds it: the listing does the same.
#include <algorithm>
#include <chrono>

#include "agents/agent_core_internal.h"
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

const std::vector<double>* AgentCore::peer_row(const Peer& peer, int m) const {
  if (!peer.pref()) return nullptr;
  if (peer.row_for_ != m) {
    peer.row_for_ = m;
    peer.row_ = thesis_row(*peer.pref(), m);
  }
  return peer.row_ ? &*peer.row_ : nullptr;
}

std::optional<std::vector<double>> AgentCore::thesis_row(const std::vector<net::PrefEntry>& pref,
                                                         int m) const {
  if (wire_ != alloc::WireFormat::kThesisPref) return row_by_target(pref, m);
  // FillPrefMatrix reads the pairs by position. The listing would take fewer pairs than
  // targets (the rest of its row stays as it was) or crash on more; we wait for a fitting one.
  if (static_cast<int>(pref.size()) != m) return std::nullopt;
  std::vector<double> row;
  for (const auto& e : pref) row.push_back(e.value);
  return row;
}

void AgentCore::enter_thesis_prefs(SimNanos now) {
  Round& r = *round_;
  int n = 1;
  for (const auto& [addr, peer] : peers_) n += r.excluded.count(addr) ? 0 : 1;
  r.dist = registry_.make_distributed(config_.allocator, config_.allocator_params);
  r.own_row = r.dist->begin(n, n - 1, own_target_costs());
  own_pref_ = thesis_pref(r.own_row);
  for (auto& [addr, peer] : peers_) {
    if (!r.excluded.count(addr)) send_tcp(addr, *own_pref_);  // SendOwnPrefs()
  }
  r.rec.prefs_sent_s = to_seconds(now);
  phase_ = AgentPhase::kWaitPrefs;
  r.phase_started = now;
  r.next_query = now + 1;  // WHAT at the next tick, as in enter_prefs()
}

void AgentCore::decide_thesis(SimNanos now) {
  Round& r = *round_;
  const int m = static_cast<int>(r.targets.size());
  std::vector<std::pair<int, std::string>> others;
  for (const auto& [addr, peer] : peers_) {
    if (!r.excluded.count(addr)) others.emplace_back(peer.order, addr);
  }
  std::sort(others.begin(), others.end());
  r.rows.clear();
  for (const auto& o : others) r.rows.push_back(o.second);
  r.rows.push_back(config_.address);
  r.rec.robots = r.rows;
  r.rec.self_row = static_cast<int>(r.rows.size()) - 1;
  // The matrix has as many rows as robots known now (TaskDecision sizes it here).
  r.own_row = r.dist->begin(static_cast<int>(r.rows.size()), r.rec.self_row, own_target_costs());
  for (const auto& addr : r.rows) {
    r.rec.costs.push_back(addr == config_.address ? r.own_row : *peer_row(peers_.at(addr), m));
    r.rec.heard_s.push_back(to_seconds(addr == config_.address ? now : peers_.at(addr).last_heard));
  }
  r.current = 0;
  phase_ = AgentPhase::kRounds;
  r.phase_started = now;
  r.next_query = now + 1;
  try_thesis_iteration(now);
}

void AgentCore::try_thesis_iteration(SimNanos now) {
  Round& r = *round_;
  const int m = static_cast<int>(r.targets.size());
  std::vector<std::vector<double>> received;
  std::vector<std::string> missing;
  for (const auto& addr : r.rows) {
    if (addr == config_.address) {
      received.push_back(r.own_row);
      continue;
    }
    if (const std::vector<double>* row = peer_row(peers_.at(addr), m)) {
      received.push_back(*row);
    } else {
      missing.push_back(addr);
    }
  }
  if (!missing.empty()) {
    if (now >= r.phase_started + from_seconds(config_.answer_timeout_s)) {
      end_round("failed",
                "iteration " + std::to_string(r.current + 1) + ": no PREF from " + missing.front(),
                now);
      return;
    }
    if (now >= r.next_query) {
      for (const auto& addr : missing) {
        ++r.rec.what_repeats;
        send_tcp(addr, net::QueryWhat{});  // CheckRobotsPrefs()
      }
      r.next_query = now + from_seconds(config_.query_interval_s);
    }
    return;
  }
  const alloc::Step step = r.dist->advance(r.current, received);
  r.rec.rounds = r.current + 1;
  r.rec.iterations = r.current + 1;
  // ComputeOwnCoupledSelectionPrefs() sends the new row every iteration, the last one too.
  r.own_row = step.outgoing;
  own_pref_ = thesis_pref(r.own_row);
  for (const auto& addr : r.rows) {
    if (addr == config_.address) continue;
    send_tcp(addr, *own_pref_);
    ++r.rec.messages;
  }
  // ResetAllRobotsPrefs(): every other robot's next row must be a new PREF.
  for (const auto& addr : r.rows) {
    if (addr != config_.address) peers_.at(addr).set_pref(std::nullopt);
  }
  ++r.current;
  if (step.done) {
    finish_distributed(step, now);
    return;
  }
  r.phase_started = now;
  r.next_query = now + from_seconds(config_.query_interval_s);
}

}  // namespace garcia::agents
