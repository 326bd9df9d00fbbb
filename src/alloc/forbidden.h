// Forbidden robot-target pairs: a cost of +inf, read as scipy's linear_sum_assignment reads it
// (the pair may not be assigned). A matrix with some is feasible when min(robots, targets)
// pairs of finite cost can be chosen with no robot and no target twice; when it is not, the
// reason names a set of robots (or targets) with too few finite partners (Hall's condition).
// NaN and -inf are never costs.
#pragma once

#include <string>

#include "alloc/cost_matrix.h"

namespace garcia::alloc {

// Throws std::invalid_argument naming the first NaN or -inf entry (+inf is allowed).
void check_no_nan_or_minus_inf(const CostMatrix& costs);
bool has_forbidden_pairs(const CostMatrix& costs);  // some entry is +inf
// "" when min(rows, cols) pairs of finite cost can be assigned; else "cost matrix is
// infeasible: ..." with the robots (or targets) that lack finite partners.
std::string infeasibility(const CostMatrix& costs);
// "" when no assigned pair is forbidden; else e.g. "robot 2 was given target 0, a forbidden
// pair (cost inf)".
std::string forbidden_pair_given(const CostMatrix& costs, const Assignment& a);

}  // namespace garcia::alloc
