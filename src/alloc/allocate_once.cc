#include "alloc/allocate_once.h"

#include <chrono>
#include <stdexcept>
#include <string>

#include "alloc/costs.h"
#include "alloc/forbidden.h"
#include "core/rng.h"

namespace garcia::alloc {

nlohmann::ordered_json allocate_once(const AllocatorRegistry& registry, const AllocateRequest& r) {
  std::unique_ptr<Allocator> solver = registry.make(r.allocator, r.params);
  const AllocatorInfo* info = registry.find(r.allocator);
  check_no_nan_or_minus_inf(r.costs);
  if (has_forbidden_pairs(r.costs)) {  // +inf: forbidden pairs, for the allocators that take them
    if (info == nullptr || !info->forbidden_pairs)
      throw std::invalid_argument(
          "allocator '" + r.allocator +
          "' does not take forbidden pairs (a cost of inf); hungarian does (the optimum over "
          "the allowed pairs, as scipy's linear_sum_assignment), or give every pair a finite "
          "cost");
    if (const std::string why = infeasibility(r.costs); !why.empty())
      throw std::invalid_argument(why);
  }
  CostMatrix used = r.costs;
  if (r.tiebreak_seed) {
    Rng rng(*r.tiebreak_seed);
    add_tiebreak(used, rng);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Solution s = solver->solve(used);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::ordered_json j;
  j["allocator"] = r.allocator;
  j["assignment"] = s.assignment;
  std::string problem = validity_problem(s.assignment, r.costs.rows(), r.costs.cols());
  if (problem.empty()) problem = forbidden_pair_given(r.costs, s.assignment);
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
