// The consensus-based bundle algorithm over the radio (alloc/cbba_agent.h; docs/allocators.md,
// "CBBA over the radio"). Each robot bids on the targets from its own costs and broadcasts its
// winning bids, winners and timestamps (Q|ip|CBBA by UDP: whoever is in range hears it) every
// query_interval_s; what it hears is resolved by the paper's Table I. It drives once nothing has
// changed for the quiet window, and goes on listening while it drives and after it arrives:
// outbid, it turns to the target it wins then (or stops when none is left); between rounds, a
// robot whose task changes begins a new round ("consensus") and drives again. Bundles of one
// (CBAA): one target per robot.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agents/decision_strategy.h"
#include "alloc/cbba_agent.h"

namespace garcia::agents {

class CbbaStrategy final : public DecisionStrategy {
 public:
  // Throws std::invalid_argument for bad parameters or bundle_length other than 1.
  CbbaStrategy(const AgentConfig& config, const alloc::AllocatorRegistry& registry);
  bool distributed() const override { return true; }
  bool waits_for_team() const override { return false; }  // bids with whom it knows
  void send_prefs(RobotContext& r, SimNanos now) override;  // starts bidding (no PREF is sent)
  void decide(RobotContext& r, SimNanos now) override;      // the same (not reached)
  void advance(RobotContext& r, SimNanos now) override;     // kRounds: after each message
  bool on_message(RobotContext& r, const net::Message& m, SimNanos now) override;  // CBBA
  bool on_arrival(RobotContext& r, SimNanos now) override;  // holds until quiet (kServing)
  void round_ended(RobotContext& r) override;               // remembers the task it ended with
  void tick(RobotContext& r, SimNanos now) override;        // broadcasts, in and out of rounds
  SimNanos wake_at() const override;                        // the next broadcast due

 private:
  void start(RobotContext& r, SimNanos now);
  void step(RobotContext& r, SimNanos now);          // broadcast when due, then act on the state
  void act(RobotContext& r, int own, SimNanos now);  // drive, redirect, hold or end the round
  int index_of(const std::string& address);          // the robot's index, added if new
  net::QueryCbba to_wire() const;                    // the agent's message, addresses for indices
  // `rec` (the round's, or the last one's between rounds) takes the current view.
  void record(DecisionRecord& rec, SimNanos now) const;
  int own_task() const;                              // the target this robot wins (-1: none)
  double quiet_s() const;                            // the quiet window, sim seconds

  alloc::CbbaConfig params_;               // as given (c_max, quiet_rounds may be 0: derived)
  double period_s_ = 1;                    // between broadcasts (query_interval_s)
  std::optional<alloc::CbbaAgent> agent_;  // this robot's CBBA state, from its first round on
  std::vector<net::Cell> targets_;         // the targets the agent bids on
  std::vector<double> costs_;              // own costs as bid on (rounded to 1/1000)
  std::vector<std::string> ids_;           // agent index -> address, ascending
  SimNanos next_send_ = 0;                 // next broadcast due
  bool dirty_ = false;                     // a peer's view differs from ours: answer it
  bool in_round_ = false;                  // bidding in a round (broadcasts every period)
  int sent_ = 0;                           // broadcasts so far
  int last_target_ = -1;                   // the target the last round ended with
};

}  // namespace garcia::agents
