// Optimal min-sum assignment (linear sum assignment), rectangular: our own implementation of
// the Jonker-Volgenant method (column reduction, reduction transfer, augmenting row
// reduction, then shortest augmenting paths with Dijkstra over dense rows). A problem with
// more robots than targets is solved transposed; one with fewer is solved as it is (rows
// m wide, no padding), starting from zero column duals.
#pragma once

#include "alloc/allocator.h"

namespace garcia::alloc {

// Optimal; +inf entries are forbidden pairs (forbidden.h), never assigned. Throws
// std::invalid_argument on NaN, -inf or an infeasible matrix.
Assignment hungarian_assignment(const CostMatrix& costs);

class HungarianAllocator : public Allocator {
 public:
  Solution solve(const CostMatrix& costs) override;  // hungarian_assignment()
};

}  // namespace garcia::alloc
