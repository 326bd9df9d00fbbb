// The thesis's column-decided task selection (Appendix H, TaskDecision / FindOnesInCol /
// ResolveConflicts / DetermineClosest) and a corrected version.
//
// Faithful version, as listed: each row holds the ranks 1..m of its targets by distance (the
// listed FillPrefMatrix for ints is not in the thesis; ranks follow the text: one = nearest).
// Columns are visited in order, wrapping; `decided` restarts at column 0; a column with one 1
// counts as decided; a column with several goes to the nearest claimant and every other
// claimant's row is shifted down by one (the entries that would reach 0 become 0) -- or zeroed
// entirely when that resolution makes decided == needed, where ResolveConflicts computes
// needed with unsigned arithmetic (so only when robots outnumber or equal targets). The loop
// ends as soon as `decided` reaches min(n, m) within a pass, even if a loser shifted earlier in
// that pass into a column already counted: with more robots than targets two robots can end
// holding one target. DetermineClosest compares the PREF distances after sorting the pairs by
// their key strings "t<j>", so with more than 10 targets it compares the distances of the
// target whose key sorts at position j ("t10" before "t2"); this is reproduced too.
//
// Corrected version: the same proposals and conflict rule (nearest claimant keeps the column,
// the others shift to their next target), but (1) it ends only after a full pass over the
// columns in which no column has two claimants, (2) it never zeroes a loser's row wholesale, and
// (3) it compares distances by target index. The result is robot-proposing deferred acceptance
// with distance preferences on both sides: always valid, and equal to greedy for any n, m.
#pragma once

#include "alloc/allocator.h"

namespace garcia::alloc {

// Appendix H as listed. `column_visits` (optional) receives the number of loop iterations.
Assignment column_decided_thesis(const CostMatrix& costs, long long* column_visits = nullptr);
// The corrected version (see above).
Assignment column_decided_corrected(const CostMatrix& costs, long long* column_visits = nullptr);

// Registry adapter: `corrected` picks the version.
class ColumnDecidedAllocator : public Allocator {
 public:
  explicit ColumnDecidedAllocator(bool corrected) : corrected_(corrected) {}
  Solution solve(const CostMatrix& costs) override;  // one of the functions above

 private:
  bool corrected_;  // false: as listed
};

}  // namespace garcia::alloc
