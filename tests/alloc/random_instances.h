// Random allocation problems for the allocator tests: robots and targets on a grid, costs as
// the thesis computes them (cell distance plus a tie-break below 0.01), all from one seed.
#pragma once

#include <vector>

#include "alloc/costs.h"
#include "core/rng.h"

namespace garcia::alloc::testing {

struct Instance {
  int n = 0;         // robots
  int m = 0;         // targets
  CostMatrix costs;  // n x m
};

// n and m uniform in [min_size, max_size], cells on a grid x grid map, tie-break added.
inline Instance random_instance(Rng& rng, int min_size = 1, int max_size = 8, int grid = 10) {
  Instance in;
  in.n = static_cast<int>(rng.uniform_int(min_size, max_size));
  in.m = static_cast<int>(rng.uniform_int(min_size, max_size));
  std::vector<Cell> robots, targets;
  for (int i = 0; i < in.n; ++i)
    robots.push_back({static_cast<int>(rng.uniform_int(0, grid - 1)),
                      static_cast<int>(rng.uniform_int(0, grid - 1))});
  for (int j = 0; j < in.m; ++j)
    targets.push_back({static_cast<int>(rng.uniform_int(0, grid - 1)),
                       static_cast<int>(rng.uniform_int(0, grid - 1))});
  in.costs = distance_costs(robots, targets);
  add_tiebreak(in.costs, rng);
  return in;
}

}  // namespace garcia::alloc::testing
