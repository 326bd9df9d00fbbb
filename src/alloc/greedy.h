// Greedy: repeatedly give the globally cheapest free robot-target pair (ties: lower robot,
// then lower target). Always valid; what column-decided computes when robots <= targets.
#pragma once

#include "alloc/allocator.h"

namespace garcia::alloc {

Assignment greedy_assignment(const CostMatrix& costs);  // O(nm log nm)

class GreedyAllocator : public Allocator {
 public:
  Solution solve(const CostMatrix& costs) override;  // greedy_assignment()
};

}  // namespace garcia::alloc
