// One allocator on one cost matrix, with no physics or sockets: the JSON document `arena
// allocate` prints and the Python package's allocate() returns, built in one place so the two
// always agree. Distributed allocators are played by the in-process round runner.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "alloc/cost_matrix.h"
#include "alloc/registry.h"

namespace garcia::alloc {

struct AllocateRequest {
  std::string allocator;                           // a registry name
  CostMatrix costs;                                // robots x targets, as given
  Params params;                                   // the allocator's key=value parameters
  std::optional<std::uint64_t> tiebreak_seed = 1;  // seed of the thesis's tie-break (a random
                                                   // amount below 0.01 per entry); none: as given
};

// {allocator, assignment, valid, [invalid_because], cost (on the costs as given), solve_ms,
// robots, targets, tiebreak, and for distributed ones (and cbba, played in rounds) rounds,
// messages, converged, agreed}.
// +inf costs are forbidden pairs, taken by the allocators whose info says forbidden_pairs (others
// are refused); the matrix must then be feasible (forbidden.h). Throws std::invalid_argument
// for an unknown name, bad parameters, a NaN or -inf cost, an infeasible matrix, and
// whatever the solver throws (e.g. a plugin's refused output, std::runtime_error).
nlohmann::ordered_json allocate_once(const AllocatorRegistry& registry, const AllocateRequest& r);

}  // namespace garcia::alloc
