#include "agents/strategy_centralized.h"

namespace garcia::agents {

CentralizedStrategy::CentralizedStrategy(const AgentConfig& config,
                                         const alloc::AllocatorRegistry& registry) {
  // One instance now, so that bad parameters fail here, not in the middle of a round.
  (void)registry.make(config.allocator, config.allocator_params);
}

void CentralizedStrategy::decide(RobotContext& r, SimNanos now) {
  const alloc::CostMatrix costs = canonical_matrix(r, now);
  Round& round = r.round();
  auto solver = r.registry().make(r.config().allocator, r.config().allocator_params);
  alloc::Solution s = solver->solve(costs);
  round.rec.assignment = s.assignment;
  round.rec.rounds = s.rounds;
  round.rec.iterations = s.iterations;
  round.rec.messages = s.messages;
  round.rec.converged = s.converged;
  round.rec.own_target = s.assignment.at(static_cast<size_t>(round.rec.self_row));
  act_on_decision(r, "the allocator gave this robot no target", now);
}

}  // namespace garcia::agents
