// The built-in `cbba`: the consensus-based bundle algorithm as a registry allocator. For now
// it is a centralized solve: it plays every robot's agent with the synchronous runner on the
// full graph (everyone in range), so it runs in `arena allocate` and in an episode as the
// other centralized allocators do. With bundles of one (the default) it is CBAA and gives
// one target per robot; with bundle_length > 1 (0 = no limit) it plans routes on the
// task-to-task costs (make_routes, --task-costs, missions).
#pragma once

#include "alloc/allocator.h"
#include "alloc/cbba_score.h"
#include "alloc/routes.h"

namespace garcia::alloc {

// --param keys: bundle_length (integer >= 0, default 1), score (linear or exp), c_max (>= 0),
// scale (> 0), max_rounds, quiet_rounds (>= 0; 0 = derived). Throws std::invalid_argument
// for an unknown key or a bad value.
CbbaConfig cbba_config_from(const Params& params);

// One target per robot. Throws std::invalid_argument at construction if bundle_length is
// not 1 (longer bundles are routes).
class CbbaAllocator : public Allocator {
 public:
  explicit CbbaAllocator(const CbbaConfig& config);
  // rounds = rounds run, iterations = the round that settled it, messages = messages
  // received, converged, agreed as the runner found them. Throws on NaN/inf costs.
  Solution solve(const CostMatrix& costs) override;

 private:
  CbbaConfig config_;  // as given (resolved per problem)
};

// Routes: each robot's path. rounds and messages as for CbbaAllocator.
class CbbaRouteAllocator : public RouteAllocator {
 public:
  explicit CbbaRouteAllocator(const CbbaConfig& config) : config_(config) {}
  RouteSolution solve(const RouteProblem& problem) override;  // check_route_problem first

 private:
  CbbaConfig config_;  // as given
};

}  // namespace garcia::alloc
