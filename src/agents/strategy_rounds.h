// The synchronous-rounds family: a distributed allocator (alloc::DistributedAllocator) whose
// round-k vector of every robot travels as Q|ip|XPREF|k|m|... (one value per target) or
// Q|ip|BID|k|target|amount (alloc/allocator.h). Lost vectors are recovered without new message
// types: a robot missing peer P's round-k vector re-sends its own round-k vector to P every
// query_interval_s; a robot that receives a round-k vector for a round it has already passed
// (or after it is done) answers with its own round-k vector (its final one for later rounds).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agents/decision_strategy.h"

namespace garcia::agents {

// One decision's exchange. At namespace scope, not nested: clang cannot use a nested struct's
// default member initializers inside its enclosing class (std::optional<State> was not
// constructible there), so the sanitizer trees did not compile.
struct RoundsExchange {
  std::unique_ptr<alloc::DistributedAllocator> dist;
  std::vector<std::string> rows;                 // the robots of the decision
  int current = 0;                               // round being collected
  std::vector<std::vector<double>> own_history;  // own vector per round, as on the wire
  bool done = false;                             // the allocator gave its answer
  std::vector<double> final_outgoing;            // when done: answer to later-round queries
  SimNanos began = 0;                            // decide(): when round 0's vector went out
};

class RoundsStrategy final : public DecisionStrategy {
 public:
  // Throws std::invalid_argument for an unknown allocator or bad parameters (made once now).
  RoundsStrategy(const AgentConfig& config, const alloc::AllocatorRegistry& registry);
  bool distributed() const override { return true; }
  void round_began(RobotContext& r) override;                  // the last round is forgotten
  void decide(RobotContext& r, SimNanos now) override;         // round 0's vector to everyone
  void advance(RobotContext& r, SimNanos now) override;        // rounds whose vectors are in
  bool on_message(RobotContext& r, const net::Message& m, SimNanos now) override;  // XPREF, BID
  void round_ended(RobotContext& r) override;  // kept to answer late vectors

 private:
  using State = RoundsExchange;
  void on_vector(RobotContext& r, const std::string& from, int round, std::vector<double> v);
  void publish(RobotContext& r, int round, const std::vector<double>& v, const std::string& to);
  std::vector<double> round_trip(const AgentConfig& config, int round,
                                 const std::vector<double>& v) const;

  alloc::WireFormat wire_;   // XPREF or BID
  std::optional<State> current_;  // the running decision's exchange, once decide() began it
  std::optional<State> last_;     // the one just finished (until the next round begins)
  // Vectors received this round, by sender then round number.
  std::map<std::string, std::map<int, std::vector<double>>> vectors_;
};

// A distributed allocator's answer (`step.done`): record it and drive, or end the round
// ("not-converged" when `stuck_unless_converged` and it did not converge, "no-target").
void finish_distributed(RobotContext& r, const alloc::Step& step, bool stuck_unless_converged,
                        SimNanos now);

}  // namespace garcia::agents
