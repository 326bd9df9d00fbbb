// Costs as the thesis computes them: the Euclidean distance between grid cells in cell units,
// plus a seeded random tie-break below 0.01 (DetermineOwnInitialPrefs, Appendix H).
#pragma once

#include <span>
#include <vector>

#include "alloc/cost_matrix.h"
#include "core/cell.h"
#include "core/rng.h"

namespace garcia::alloc {

inline constexpr double kTieBreakRange = 0.01;  // the thesis adds rand()/RAND_MAX * .01

// sqrt((r1-r2)^2 + (c1-c2)^2): distance between two cells in cell units.
double cell_distance(Cell a, Cell b);
// Robots x targets matrix of cell distances, no tie-break.
CostMatrix distance_costs(const std::vector<Cell>& robots, const std::vector<Cell>& targets);
// One tie-break amount, uniform in [0, 0.01), drawn from `rng`.
double tiebreak_amount(Rng& rng);
// Adds a tie-break amount to every entry of `row`, in target order (what one robot does).
void add_tiebreak(std::span<double> row, Rng& rng);
// Adds a tie-break amount to every entry, row by row (robot 0's targets first).
void add_tiebreak(CostMatrix& costs, Rng& rng);

}  // namespace garcia::alloc
