// The thesis's Appendix C exchange for a distributed allocator (alloc::WireFormat::kThesisPref,
// docs/protocol.md "Coupled selection as Appendix C sends it"), so that this project's robots
// and the thesis's AppServer can decide in one team:
//  - the initial PREF carries the allocator's round-0 vector (1 - d/d_max), in target order,
//    keys t<j>, no tie-break (DetermineOwnPrefs, SendOwnPrefs);
//  - the matrix rows are the other robots in the order this robot learnt them, itself last
//    (FillPrefMatrix); received values are taken by position (the t<j> keys are not read);
//  - every iteration: advance() on the matrix, a plain PREF with the new row to every robot
//    (ComputeOwnCoupledSelectionPrefs), the others' rows forgotten (ResetAllRobotsPrefs), then
//    WHAT every query_interval_s of each robot whose new PREF has not come (CheckRobotsPrefs);
//  - WHAT is answered with the current row, as the listing answers with its prefs.
// The own row is kept as computed, not as the wire rounds it: the listing does the same.
#pragma once

#include <memory>

#include "agents/decision_strategy.h"

namespace garcia::agents {

class ThesisPrefStrategy final : public DecisionStrategy {
 public:
  // Throws std::invalid_argument for an unknown allocator or bad parameters (made once now).
  ThesisPrefStrategy(const AgentConfig& config, const alloc::AllocatorRegistry& registry);
  bool distributed() const override { return true; }
  void send_prefs(RobotContext& r, SimNanos now) override;  // round 0's vector as PREF
  // By position, when the PREF has m pairs (FillPrefMatrix reads them so).
  std::optional<std::vector<double>> pref_row(const std::vector<net::PrefEntry>& pref,
                                              int m) const override;
  void decide(RobotContext& r, SimNanos now) override;   // rows as learnt, self last
  void advance(RobotContext& r, SimNanos now) override;  // one iteration once every row is in
  void round_ended(RobotContext& r) override;            // the allocator is dropped

 private:
  std::unique_ptr<alloc::DistributedAllocator> dist_;  // this round's allocator
  int current_ = 0;                                    // iterations done
};

}  // namespace garcia::agents
