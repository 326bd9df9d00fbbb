// The centralized one-shot family: every robot builds the same matrix in canonical order and
// runs the same centralized allocator on it (alloc::Allocator::solve), so every robot derives
// the same assignment without further messages (docs/protocol.md, "The decision round").
#pragma once

#include <memory>

#include "agents/decision_strategy.h"

namespace garcia::agents {

class CentralizedStrategy final : public DecisionStrategy {
 public:
  // Throws std::invalid_argument for an unknown allocator or bad parameters (made once now).
  CentralizedStrategy(const AgentConfig& config, const alloc::AllocatorRegistry& registry);
  void decide(RobotContext& r, SimNanos now) override;  // solve; drive to own target
};

}  // namespace garcia::agents
