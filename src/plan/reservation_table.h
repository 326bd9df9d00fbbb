// The space-time reservation table of cooperative A* (Silver 2005): which cell is taken by a
// robot already planned, and when, in slots. Every reservation is widened by a safety margin on
// both sides, so two robots' cover of one cell is always at least the margin apart in time.
#pragma once

#include <limits>
#include <utility>
#include <vector>

namespace garcia::plan {

class ReservationTable {
 public:
  static constexpr int kForever = std::numeric_limits<int>::max();  // end of a hold

  ReservationTable(int cells, int margin_slots);  // cells of the map, margin in slots (>= 0)
  void reserve(int cell, int begin, int end);     // a robot covers the cell during [begin, end)
  void hold(int cell, int from);                  // a robot stays on the cell from `from` on
  bool free(int cell, int begin, int end) const;  // nobody's widened cover meets [begin, end)
  bool free_from(int cell, int from) const;       // nobody's widened cover meets [from, inf)
  bool held(int cell) const;       // some robot stays on the cell for ever (from some time)
  int free_after(int cell) const;  // first slot from which the cell stays free (kForever: held)
  int last_finite_end() const { return last_end_; }  // latest end of a reservation, holds aside

 private:
  int margin_;
  std::vector<std::vector<std::pair<int, int>>> taken_;  // per cell: widened [begin, end)
  int last_end_ = 0;
};

}  // namespace garcia::plan
