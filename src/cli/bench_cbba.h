// `arena bench alloc`'s CBBA section: rounds, messages and bytes of the synchronous CBBA
// runner against team size and network diameter (full graph, ring, line), bundles of one
// and unlimited bundles (routes), on robots and tasks at random points.
#pragma once

#include <cstdint>
#include <vector>

namespace garcia::cli {

// One line per team size, graph and bundle length: means over `reps` seeded problems of n
// robots and n tasks uniform in [0, side)^2.
void run_cbba_bench(const std::vector<int>& teams, int reps, std::uint64_t seed, double side);

}  // namespace garcia::cli
