#include "alloc/allocate_once.h"

#include <chrono>

#include "alloc/costs.h"
#include "core/rng.h"

namespace garcia::alloc {

nlohmann::ordered_json allocate_once(const AllocatorRegistry& registry, const AllocateRequest& r) {
  std::unique_ptr<Allocator> solver = registry.make(r.allocator, r.params);
  r.costs.check_finite();
  CostMatrix used = r.costs;
  if (r.tiebreak_seed) {
    Rng rng(*r.tiebreak_seed);
    add_tiebreak(used, rng);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Solution s = solver->solve(used);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const AllocatorInfo* info = registry.find(r.allocator);
  nlohmann::ordered_json j;
  j["allocator"] = r.allocator;
  j["assignment"] = s.assignment;
  const std::string problem = validity_problem(s.assignment, r.costs.rows(), r.costs.cols());
  j["valid"] = problem.empty();
  if (!problem.empty()) j["invalid_because"] = problem;
  j["cost"] = total_cost(r.costs, s.assignment);  // on the costs as given
  j["solve_ms"] = ms;
  j["robots"] = r.costs.rows();
  j["targets"] = r.costs.cols();
  j["tiebreak"] = r.tiebreak_seed.has_value();
  if (info && (info->distributed || s.rounds > 0)) {  // cbba: centralized, played in rounds
    j["rounds"] = s.rounds;
    j["messages"] = s.messages;
    j["converged"] = s.converged;
    j["agreed"] = s.agreed;
  }
  return j;
}

}  // namespace garcia::alloc
