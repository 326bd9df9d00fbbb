#include "agents/strategy_cbba.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agents/pref_costs.h"
#include "alloc/cbba_allocator.h"
#include "alloc/cbba_table.h"
#include "core/log.h"
#include "net/address.h"
#include "net/codec.h"

namespace garcia::agents {

namespace {

constexpr double kUnits = 1000;  // costs are bid on in thousandths (short, exact bids)

// Sim time as CBBA's clock: whole milliseconds, 1 ms after the instant (times must be > 0), so
// that a timestamp goes on the wire as a short decimal and comes back as the same double.
double cbba_time(SimNanos now) {
  return static_cast<double>(now / 1'000'000 + 1) / 1000.0;
}

// A bound on any reachable own cost on this map, in the costs' own unit: the map's diagonal in
// cells (euclidean), or four times every cell's side (path: a path visits a cell once; pivots'
// wheel travel is less than a side per cell). Every robot of the team derives the same bound.
double cost_bound(const AgentConfig& config, int rows, int cols) {
  if (config.costs == kPathCosts) return 4.0 * rows * cols * config.grid.square;
  return std::hypot(rows, cols) + 1;
}

}  // namespace

CbbaStrategy::CbbaStrategy(const AgentConfig& config, const alloc::AllocatorRegistry& registry)
    : params_(alloc::cbba_config_from(config.allocator_params)),
      period_s_(config.query_interval_s) {
  (void)registry;
  if (params_.bundle_length != 1) {
    throw std::invalid_argument(
        "cbba: over the radio each robot drives to one target (bundle_length=1); routes "
        "(bundle_length=" +
        std::to_string(params_.bundle_length) +
        ") run in a mission that replans, or in arena allocate with --task-costs");
  }
}

int CbbaStrategy::index_of(const std::string& address) {
  auto it = std::lower_bound(ids_.begin(), ids_.end(), address, net::address_less);
  const int at = static_cast<int>(it - ids_.begin());
  if (it != ids_.end() && *it == address) return at;
  ids_.insert(it, address);
  agent_->add_agent(at);
  return at;
}

int CbbaStrategy::own_task() const {
  return agent_ && !agent_->path().empty() ? agent_->path().front() : -1;
}

double CbbaStrategy::quiet_s() const {
  // The paper's "no change for a network diameter's worth of rounds": a robot does not know
  // the diameter, and the robots it knows less one bound it.
  const int known = static_cast<int>(ids_.size());
  const int rounds = params_.quiet_rounds > 0 ? params_.quiet_rounds : std::max(2, known - 1);
  return rounds * period_s_;
}

SimNanos CbbaStrategy::wake_at() const {
  // In a round: every broadcast. Between rounds: only to answer a peer that sees otherwise.
  if (!agent_ || (!dirty_ && !in_round_)) return INT64_MAX;
  return next_send_;
}

void CbbaStrategy::send_prefs(RobotContext& r, SimNanos now) {
  start(r, now);
}

void CbbaStrategy::decide(RobotContext& r, SimNanos now) {
  start(r, now);
}

void CbbaStrategy::start(RobotContext& r, SimNanos now) {
  Round& round = r.round();
  const AgentConfig& config = r.config();
  if (!agent_ || targets_ != round.targets) {  // a new problem: bid afresh
    targets_ = round.targets;
    std::vector<double> units;
    costs_.clear();
    for (double c : r.own_target_costs()) {
      units.push_back(std::round(c * kUnits));
      costs_.push_back(units.back() / kUnits);
    }
    alloc::CbbaConfig c = params_;
    c.c_max = std::ceil(
        (params_.c_max >= 0 ? params_.c_max : cost_bound(config, round.map_rows, round.map_cols)) *
        kUnits);
    if (c.scale > 0)
      c.scale *= kUnits;
    else
      c.scale = c.c_max;
    ids_ = {config.address};
    for (const auto& [addr, peer] : r.peers()) {
      if (!round.excluded.count(addr)) ids_.push_back(addr);
    }
    std::sort(ids_.begin(), ids_.end(), net::address_less);
    const int self =
        static_cast<int>(std::find(ids_.begin(), ids_.end(), config.address) - ids_.begin());
    agent_.emplace(self, static_cast<int>(ids_.size()), units, alloc::CostMatrix(), c);
    sent_ = 0;
    dirty_ = false;
  }
  in_round_ = true;
  round.rec.prefs_sent_s = to_seconds(now);
  r.set_phase(AgentPhase::kRounds);
  round.phase_started = now;
  next_send_ = now;  // the first broadcast now
  step(r, now);
}

net::QueryCbba CbbaStrategy::to_wire() const {
  net::QueryCbba q;
  q.iteration = sent_;
  const auto& ts = agent_->timestamps();
  const auto& z = agent_->winners();
  std::vector<int> wire(ids_.size(), -1);  // agent index -> index in q.agents
  auto name = [&](int k) {
    if (wire[static_cast<std::size_t>(k)] >= 0) return;
    wire[static_cast<std::size_t>(k)] = static_cast<int>(q.agents.size());
    q.agents.push_back(ids_[static_cast<std::size_t>(k)]);
    q.times.push_back(ts[static_cast<std::size_t>(k)]);
  };
  for (int k = 0; k < static_cast<int>(ids_.size()); ++k) {
    if (ts[static_cast<std::size_t>(k)] > 0 || k == agent_->self()) name(k);
  }
  for (int w : z) {
    if (w >= 0) name(w);
  }
  q.bids = agent_->bids();
  for (int w : z) q.winners.push_back(w < 0 ? -1 : wire[static_cast<std::size_t>(w)]);
  return q;
}

bool CbbaStrategy::on_message(RobotContext& r, const net::Message& m, SimNanos now) {
  const auto* q = std::get_if<net::QueryCbba>(&m.body);
  if (!q) return false;
  if (!agent_) return true;  // not bidding yet: the sender broadcasts again
  if (q->bids.size() != targets_.size()) {
    GARCIA_LOG(kDebug, "agent") << r.config().address << ": CBBA from " << m.sender << " bids on "
                                << q->bids.size() << " targets, not " << targets_.size();
    return true;
  }
  try {
    for (const std::string& a : q->agents) index_of(a);  // every robot named gets its index
    const int from = index_of(m.sender);
    alloc::CbbaMessage msg;
    msg.bids = q->bids;
    msg.timestamps.assign(ids_.size(), 0.0);
    for (std::size_t k = 0; k < q->agents.size(); ++k) {
      msg.timestamps[static_cast<std::size_t>(index_of(q->agents[k]))] = q->times[k];
    }
    for (int w : q->winners) {
      msg.winners.push_back(w < 0 ? alloc::kNoWinner
                                  : index_of(q->agents[static_cast<std::size_t>(w)]));
    }
    const bool changed = agent_->receive(from, msg, cbba_time(now));
    // A peer that sees the assignment otherwise hears from us, in a round or not.
    if (changed || msg.bids != agent_->bids() || msg.winners != agent_->winners()) dirty_ = true;
  } catch (const std::invalid_argument& e) {
    GARCIA_LOG(kWarn, "agent") << r.config().address << ": CBBA from " << m.sender
                               << " ignored: " << e.what();
  }
  return true;
}

void CbbaStrategy::step(RobotContext& r, SimNanos now) {
  if (!agent_) return;
  const double t = cbba_time(now);
  agent_->build_bundle(t);  // phase 1 after whatever came in (outbid: the next best target)
  if (now >= next_send_ && (in_round_ || dirty_)) {
    net::QueryCbba q = to_wire();
    const std::size_t bytes =
        net::format_message(net::Message{r.config().address, q}, r.config().format).size();
    if (bytes > net::kMaxMessageBytes) {  // no parts for CBBA yet: say so instead of silence
      in_round_ = dirty_ = false;
      if (r.in_round()) {
        r.end_round("failed",
                    "cbba: its message for " + std::to_string(ids_.size()) + " robots and " +
                        std::to_string(targets_.size()) + " targets is " + std::to_string(bytes) +
                        " bytes, over the " + std::to_string(net::kMaxMessageBytes) +
                        "-byte limit (about 15 robots and 15 targets fit)",
                    now);
      }
      return;
    }
    r.broadcast(std::move(q));
    ++sent_;
    dirty_ = false;
    next_send_ = now + from_seconds(period_s_);
    if (r.in_round()) ++r.round().rec.messages;
  }
  if (!r.in_round()) {
    // Between rounds: the task this robot wins changed (it was outbid, or a target came
    // free): a new round, which drives there. Else the last round's view follows the consensus.
    if (r.phase() == AgentPhase::kIdle && own_task() != last_target_) {
      r.rejoin(now);
    } else if (DecisionRecord* last = r.last_decision(); last && last->allocator == "cbba") {
      record(*last, now);
    }
    return;
  }
  r.round().rows = ids_;
  record(r.round().rec, now);
  act(r, own_task(), now);
}

void CbbaStrategy::act(RobotContext& r, int own, SimNanos now) {
  Round& round = r.round();
  const double t = cbba_time(now);
  switch (r.phase()) {
    case AgentPhase::kRounds: {
      if (!agent_->converged(t, quiet_s())) return;
      round.rec.converged = true;
      round.rec.own_target = own;
      round.rec.decided_s = to_seconds(now);
      round.stamp_decided();
      GARCIA_LOG(kInfo, "agent") << r.config().address << ": cbba quiet after " << sent_
                                 << " broadcasts with " << ids_.size() << " robots: t" << own;
      if (own >= 0) {
        r.drive_to(own, now);
      } else {
        r.end_round("no-target", "cbba: every target is held by a robot that bids more", now);
      }
      return;
    }
    case AgentPhase::kMoving:
      if (own == round.target) return;
      GARCIA_LOG(kInfo, "agent") << r.config().address << ": cbba: outbid on t" << round.target
                                 << ", now t" << own << " at " << to_seconds(now) << " s";
      round.rec.own_target = own;
      r.redirect(own, now);
      return;
    case AgentPhase::kServing:
      if (own != round.target) {
        round.rec.own_target = own;
        r.redirect(own, now);
      } else if (agent_->converged(t, quiet_s())) {
        r.end_round("arrived", "", now);
      }
      return;
    default:
      return;  // kStopping: the redirect (or the host's STOP) is under way
  }
}

bool CbbaStrategy::on_arrival(RobotContext& r, SimNanos now) {
  (void)now;
  r.set_phase(AgentPhase::kServing);  // hold the target while the consensus may still move it
  return true;
}

void CbbaStrategy::tick(RobotContext& r, SimNanos now) {
  step(r, now);
}

void CbbaStrategy::advance(RobotContext& r, SimNanos now) {
  step(r, now);
}

void CbbaStrategy::round_ended(RobotContext& r) {
  (void)r;
  in_round_ = false;
  last_target_ = own_task();  // only a change from here begins a new round
}

void CbbaStrategy::record(DecisionRecord& rec, SimNanos now) const {
  const std::size_t n = ids_.size();
  rec.robots = ids_;
  rec.self_row = agent_->self();
  rec.costs.assign(n, {});
  rec.costs[static_cast<std::size_t>(rec.self_row)] = costs_;
  rec.heard_s.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    // The newest news of each robot: its timestamp (1 ms after the instant), own row now.
    const double s = agent_->timestamps()[k];
    rec.heard_s[k] =
        static_cast<int>(k) == rec.self_row ? to_seconds(now) : std::max(0.0, s - 0.001);
  }
  rec.assignment.assign(n, -1);
  const auto& z = agent_->winners();
  for (std::size_t j = 0; j < z.size(); ++j) {
    const int w = z[j];
    if (w >= 0 && rec.assignment[static_cast<std::size_t>(w)] < 0) {
      rec.assignment[static_cast<std::size_t>(w)] = static_cast<int>(j);
    }
  }
  rec.rounds = sent_;
  rec.iterations = sent_;
}

}  // namespace garcia::agents
