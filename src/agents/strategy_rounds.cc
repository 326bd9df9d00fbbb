#include "agents/strategy_rounds.h"

#include <algorithm>
#include <cmath>

#include "core/log.h"

namespace garcia::agents {

namespace {

net::Body vector_body(alloc::WireFormat wire, int round, const std::vector<double>& v) {
  if (wire == alloc::WireFormat::kBid) {
    return net::QueryBid{round, static_cast<int>(std::lround(v.at(0))), v.at(1)};
  }
  net::QueryIterPref x;
  x.iteration = round;
  for (size_t j = 0; j < v.size(); ++j) {
    x.entries.push_back(
        net::PrefEntry{static_cast<float>(v[j]), "t" + std::to_string(j), static_cast<int>(j)});
  }
  return x;
}

// A received vector fit for the allocator: XPREF with m values; BID {target, amount} with the
// target -1 or below max(n, m) (the auction pads rectangular problems with dummy targets).
bool vector_fits(alloc::WireFormat wire, const std::vector<double>& v, int n, int m) {
  if (wire == alloc::WireFormat::kBid) {
    return v.size() == 2 && v[0] >= -1 && v[0] < std::max(n, m) && std::isfinite(v[1]);
  }
  return static_cast<int>(v.size()) == m &&
         std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

RoundsStrategy::RoundsStrategy(const AgentConfig& config,
                               const alloc::AllocatorRegistry& registry)
    : wire_(registry.find(config.allocator)->wire) {
  // One instance now, so that bad parameters fail here, not in the middle of a round.
  (void)registry.make_distributed(config.allocator, config.allocator_params);
}

std::vector<double> RoundsStrategy::round_trip(const AgentConfig& config, int round,
                                               const std::vector<double>& v) const {
  // An XPREF too long for 512 bytes goes as XPREFC parts: check the parts reassemble.
  const net::Body body = wire_round_trip(config.address, vector_body(wire_, round, v),
                                         config.format);
  if (auto* bid = std::get_if<net::QueryBid>(&body)) {
    return {static_cast<double>(bid->target), bid->amount};
  }
  const auto& x = std::get<net::QueryIterPref>(body);
  return *row_by_target(x.entries, static_cast<int>(x.entries.size()));
}

void RoundsStrategy::publish(RobotContext& r, int round, const std::vector<double>& v,
                             const std::string& to) {
  r.send(to, vector_body(wire_, round, v));
  if (r.in_round()) ++r.round().rec.messages;
}

void RoundsStrategy::round_began(RobotContext& r) {
  (void)r;
  last_.reset();
}

void RoundsStrategy::round_ended(RobotContext& r) {
  (void)r;
  vectors_.clear();  // the next decision starts from fresh vectors
  last_ = std::move(current_);
  current_.reset();
}

bool RoundsStrategy::on_message(RobotContext& r, const net::Message& m, SimNanos now) {
  (void)now;
  if (auto* x = std::get_if<net::QueryIterPref>(&m.body)) {
    auto row = row_by_target(x->entries, static_cast<int>(x->entries.size()));
    if (!row) {
      GARCIA_LOG(kWarn, "agent") << r.config().address << ": XPREF from " << m.sender
                                 << " does not name each target once; ignored";
      return true;
    }
    on_vector(r, m.sender, x->iteration, std::move(*row));
    return true;
  }
  if (auto* bid = std::get_if<net::QueryBid>(&m.body)) {
    on_vector(r, m.sender, bid->round, {static_cast<double>(bid->target), bid->amount});
    return true;
  }
  return false;
}

void RoundsStrategy::on_vector(RobotContext& r, const std::string& from, int round,
                               std::vector<double> v) {
  // The decision this vector can belong to: the running one, else the one just finished.
  State* src = current_ ? &*current_ : nullptr;
  bool stale = false;
  if (!src && !r.in_round() && last_ && last_->done) {
    src = &*last_;
    stale = true;  // a laggard of the previous decision: answer it, do not keep its vector
  }
  if (!stale) vectors_[from][round] = std::move(v);
  if (!src || std::find(src->rows.begin(), src->rows.end(), from) == src->rows.end()) return;
  if (src->done) {
    bool have = round < static_cast<int>(src->own_history.size());
    const std::vector<double>& mine =
        have ? src->own_history[static_cast<size_t>(round)] : src->final_outgoing;
    if (!mine.empty()) publish(r, round, round_trip(r.config(), round, mine), from);
  } else if (round < src->current) {
    publish(r, round, src->own_history[static_cast<size_t>(round)], from);
  }
}

void RoundsStrategy::decide(RobotContext& r, SimNanos now) {
  (void)canonical_matrix(r, now);  // the rows, and the matrix kept in the record
  Round& round = r.round();
  const AgentConfig& config = r.config();
  State& s = current_.emplace();
  s.rows = round.rows;
  s.dist = r.registry().make_distributed(config.allocator, config.allocator_params);
  s.began = now;
  std::vector<double> v0 =
      s.dist->begin(static_cast<int>(round.rows.size()), round.rec.self_row, round.own_row);
  s.current = 0;
  s.own_history.push_back(round_trip(config, 0, v0));
  for (const auto& addr : round.rows) {
    if (addr != config.address) publish(r, 0, s.own_history[0], addr);
  }
  r.set_phase(AgentPhase::kRounds);
  round.phase_started = now;
  round.next_query = now + from_seconds(config.query_interval_s);
  advance(r, now);
}

void RoundsStrategy::advance(RobotContext& r, SimNanos now) {
  if (!current_) return;
  Round& round = r.round();
  State& s = *current_;
  const AgentConfig& config = r.config();
  const int m = static_cast<int>(round.targets.size());
  if (now >= s.began + from_seconds(2 * config.answer_timeout_s)) {
    round.rec.converged = false;
    r.end_round("not-converged",
                "no assignment after " + std::to_string(s.current) + " rounds in " +
                    std::to_string(static_cast<int>(2 * config.answer_timeout_s)) +
                    " s (two answer timeouts): the robots' views of the team may differ",
                now);
    return;
  }
  while (r.phase() == AgentPhase::kRounds) {
    const int k = s.current;
    std::vector<std::vector<double>> received;
    std::vector<std::string> missing;
    for (const auto& addr : s.rows) {
      if (addr == config.address) {
        received.push_back(s.own_history[static_cast<size_t>(k)]);
        continue;
      }
      const auto& vectors = vectors_[addr];
      auto it = vectors.find(k);
      if (it != vectors.end() &&
          vector_fits(wire_, it->second, static_cast<int>(s.rows.size()), m)) {
        received.push_back(it->second);
      } else {
        missing.push_back(addr);
      }
    }
    if (!missing.empty()) {
      if (now >= round.phase_started + from_seconds(config.answer_timeout_s)) {
        round.rec.rounds = k;
        round.rec.iterations = k;
        r.end_round("failed",
                    "round " + std::to_string(k) + ": no vector from " + missing.front(), now);
        return;
      }
      if (now >= round.next_query) {
        for (const auto& addr : missing) {
          publish(r, k, s.own_history[static_cast<size_t>(k)], addr);
        }
        round.next_query = now + from_seconds(config.query_interval_s);
      }
      return;
    }
    alloc::Step step = s.dist->advance(k, received);
    round.rec.rounds = k + 1;
    round.rec.iterations = k + 1;
    if (step.done) {
      s.done = true;
      s.final_outgoing = step.outgoing;
      finish_distributed(r, step, false, now);
      return;
    }
    s.own_history.push_back(round_trip(config, k + 1, step.outgoing));
    s.current = k + 1;
    for (const auto& addr : s.rows) {
      if (addr != config.address) publish(r, k + 1, s.own_history.back(), addr);
    }
    round.phase_started = now;
    round.next_query = now + from_seconds(config.query_interval_s);
  }
}

void finish_distributed(RobotContext& r, const alloc::Step& step, bool stuck_unless_converged,
                        SimNanos now) {
  Round& round = r.round();
  const int m = static_cast<int>(round.targets.size());
  round.rec.assignment = step.assignment;
  // Appendix C without convergence never picks a target; the view is kept for the result.
  const bool stuck = !step.converged && stuck_unless_converged;
  round.rec.own_target = stuck ? -1 : step.own_target;
  round.rec.converged = step.converged;
  round.rec.decided_s = to_seconds(now);
  round.stamp_decided();
  std::string view;  // "127.0.0.10->t2 127.0.0.11->t-1 ..." in row order
  for (size_t i = 0; i < round.rows.size() && i < step.assignment.size(); ++i) {
    view += (i ? " " : "") + round.rows[i] + "->t" + std::to_string(step.assignment[i]);
  }
  GARCIA_LOG(kInfo, "agent") << r.config().address << ": assignment after "
                             << round.rec.iterations << " iterations: " << view;
  if (stuck) {
    // Appendix C never leaves its loop without converging, so it never moves: neither do we.
    r.end_round("not-converged",
                step.detail.empty() ? "the allocator stopped at its iteration limit" : step.detail,
                now);
  } else if (step.own_target < 0 || step.own_target >= m) {
    r.end_round("no-target",
                step.converged ? "the allocator gave this robot no target"
                               : "the allocator stopped at its iteration limit",
                now);
  } else {
    r.drive_to(step.own_target, now);
  }
}

}  // namespace garcia::agents
