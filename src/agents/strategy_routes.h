// The routes family (a mission that replans, docs/missions.md "Routes"): every robot builds the
// canonical matrix and the task-to-task costs, runs the same route allocator
// (alloc::RouteAllocator; a one-target allocator through the adapter), and drives its own route
// task by task, holding each task's cell for its service time before driving on.
#pragma once

#include <cstddef>
#include <vector>

#include "agents/decision_strategy.h"

namespace garcia::agents {

class RoutesStrategy final : public DecisionStrategy {
 public:
  // Throws std::invalid_argument for an unknown allocator or bad parameters (made once now).
  RoutesStrategy(const AgentConfig& config, const alloc::AllocatorRegistry& registry);
  void round_began(RobotContext& r) override;                // no route yet
  void decide(RobotContext& r, SimNanos now) override;       // routes; drive to the first task
  bool on_arrival(RobotContext& r, SimNanos now) override;   // hold it, then the next task
  void serve(RobotContext& r, SimNanos now) override;        // held long enough: drive on

 private:
  // m x m travel between the round's targets, by the PREF's cost rule, facing North at each.
  alloc::CostMatrix task_costs(RobotContext& r) const;

  std::vector<int> route_;   // own tasks in order (route_[leg_] = the round's target)
  std::size_t leg_ = 0;      // the task being driven to or held
  SimNanos serve_until_ = 0;  // kServing: when to drive on
};

}  // namespace garcia::agents
