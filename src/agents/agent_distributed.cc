// AgentCore: synchronous rounds of a distributed allocator over the wire. Round k's vector of
// every robot travels as Q|ip|XPREF|k|m|... (one value per target) or Q|ip|BID|k|target|amount
// (alloc/allocator.h). Lost vectors are recovered without new message types: a
// robot missing peer P's round-k vector re-sends its own round-k vector to P every
// query_interval_s; a robot that receives a round-k vector for a round it has already passed
// (or after it is done) answers with its own round-k vector (its final vector for later rounds).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agents/agent_core_internal.h"
#include "core/log.h"
#include "net/chunking.h"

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

std::vector<double> AgentCore::wire_round_trip(int round, const std::vector<double>& v) const {
  net::Body body = vector_body(wire_, round, v);
  // An XPREF too long for 512 bytes goes as XPREFC parts: check the parts reassemble.
  net::ParseResult r =
      net::parse_wire(net::format_wire(net::Message{config_.address, body}, config_.format));
  if (!r.ok()) {  // a caller bug (e.g. a non-finite value): this round ends "failed"
    throw std::runtime_error("own round vector does not parse back: " + r.reason);
  }
  if (auto* bid = std::get_if<net::QueryBid>(&r.message.body)) {
    return {static_cast<double>(bid->target), bid->amount};
  }
  const auto& x = std::get<net::QueryIterPref>(r.message.body);
  return *row_by_target(x.entries, static_cast<int>(x.entries.size()));
}

void AgentCore::publish_round_vector(int round, const std::vector<double>& v,
                                     const std::string& to) {
  send_tcp(to, vector_body(wire_, round, v));
  if (round_) ++round_->rec.messages;
}

void AgentCore::on_round_vector(const std::string& from, int round, std::vector<double> v) {
  // The decision this vector can belong to: the running one, else the one just finished.
  Round* src = round_ && round_->dist ? round_.get() : nullptr;
  bool stale = false;
  if (!src && !round_ && last_round_ && last_round_->dist && last_round_->done) {
    src = last_round_.get();
    stale = true;  // a laggard of the previous decision: answer it, do not keep its vector
  }
  if (!stale) peers_.at(from).round_vectors[round] = std::move(v);
  if (!src || std::find(src->rows.begin(), src->rows.end(), from) == src->rows.end()) return;
  if (src->done) {
    bool have = round < static_cast<int>(src->own_history.size());
    const std::vector<double>& mine =
        have ? src->own_history[static_cast<size_t>(round)] : src->final_outgoing;
    if (!mine.empty()) publish_round_vector(round, wire_round_trip(round, mine), from);
  } else if (round < src->current) {
    publish_round_vector(round, src->own_history[static_cast<size_t>(round)], from);
  }
}

void AgentCore::try_advance_rounds(SimNanos now) {
  Round& r = *round_;
  const int m = static_cast<int>(r.targets.size());
  while (phase_ == AgentPhase::kRounds) {
    const int k = r.current;
    std::vector<std::vector<double>> received;
    std::vector<std::string> missing;
    for (const auto& addr : r.rows) {
      if (addr == config_.address) {
        received.push_back(r.own_history[static_cast<size_t>(k)]);
        continue;
      }
      auto& vectors = peers_.at(addr).round_vectors;
      auto it = vectors.find(k);
      if (it != vectors.end() &&
          vector_fits(wire_, it->second, static_cast<int>(r.rows.size()), m)) {
        received.push_back(it->second);
      } else {
        missing.push_back(addr);
      }
    }
    if (!missing.empty()) {
      if (now >= r.phase_started + from_seconds(config_.answer_timeout_s)) {
        r.rec.rounds = k;
        r.rec.iterations = k;
        end_round("failed", "round " + std::to_string(k) + ": no vector from " + missing.front(),
                  now);
        return;
      }
      if (now >= r.next_query) {
        for (const auto& addr : missing) {
          publish_round_vector(k, r.own_history[static_cast<size_t>(k)], addr);
        }
        r.next_query = now + from_seconds(config_.query_interval_s);
      }
      return;
    }
    alloc::Step step = r.dist->advance(k, received);
    r.rec.rounds = k + 1;
    r.rec.iterations = k + 1;
    if (step.done) {
      finish_distributed(step, now);
      return;
    }
    r.own_history.push_back(wire_round_trip(k + 1, step.outgoing));
    r.current = k + 1;
    for (const auto& addr : r.rows) {
      if (addr != config_.address) publish_round_vector(k + 1, r.own_history.back(), addr);
    }
    r.phase_started = now;
    r.next_query = now + from_seconds(config_.query_interval_s);
  }
}

void AgentCore::finish_distributed(const alloc::Step& step, SimNanos now) {
  Round& r = *round_;
  const int m = static_cast<int>(r.targets.size());
  r.done = true;
  r.final_outgoing = step.outgoing;
  r.rec.assignment = step.assignment;
  // Appendix C without convergence never picks a target; the view is kept for the result.
  const bool stuck = !step.converged && wire_ == alloc::WireFormat::kThesisPref;
  r.rec.own_target = stuck ? -1 : step.own_target;
  r.rec.converged = step.converged;
  r.rec.decided_s = to_seconds(now);
  r.stamp_decided();
  std::string view;  // "127.0.0.10->t2 127.0.0.11->t-1 ..." in row order
  for (size_t i = 0; i < r.rows.size() && i < step.assignment.size(); ++i) {
    view += (i ? " " : "") + r.rows[i] + "->t" + std::to_string(step.assignment[i]);
  }
  GARCIA_LOG(kInfo, "agent") << config_.address << ": assignment after " << r.rec.iterations
                             << " iterations: " << view;
  if (stuck) {
    // Appendix C never leaves its loop without converging, so it never moves: neither do we.
    end_round("not-converged",
              step.detail.empty() ? "the allocator stopped at its iteration limit" : step.detail,
              now);
  } else if (step.own_target < 0 || step.own_target >= m) {
    end_round("no-target",
              step.converged ? "the allocator gave this robot no target"
                             : "the allocator stopped at its iteration limit",
              now);
  } else {
    start_motion(step.own_target, now);
  }
}

}  // namespace garcia::agents
