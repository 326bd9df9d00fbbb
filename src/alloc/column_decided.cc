#include "alloc/column_decided.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "alloc/index.h"

namespace garcia::alloc {

namespace {

// Robot i's targets from nearest to farthest: the thesis sorts pair<distance, key> so equal
// distances fall back to the key string "t<j>".
std::vector<std::vector<int>> preference_orders(const CostMatrix& c) {
  std::vector<std::string> keys(at(c.cols()));
  for (int j = 0; j < c.cols(); ++j) keys[at(j)] = "t" + std::to_string(j);
  std::vector<std::vector<int>> orders(at(c.rows()));
  for (int i = 0; i < c.rows(); ++i) {
    std::vector<int>& o = orders[at(i)];
    o.resize(at(c.cols()));
    std::iota(o.begin(), o.end(), 0);
    std::sort(o.begin(), o.end(), [&](int a, int b) {
      if (c.at(i, a) != c.at(i, b)) return c.at(i, a) < c.at(i, b);
      return keys[at(a)] < keys[at(b)];
    });
  }
  return orders;
}

// The state of the rank matrix: row i's entries are its ranks minus shift[i] (never below 0),
// or all 0 once zeroed. Its 1 is at orders[i][shift[i]] while shift[i] < m and not zeroed.
struct Ranks {
  std::vector<std::vector<int>> orders;  // per row, targets nearest first
  std::vector<int> shift;                // losses so far
  std::vector<char> zeroed;              // ResolveConflicts zeroed the whole row
  std::vector<std::vector<int>> ones;    // per column, rows with a 1 there (kept sorted)

  explicit Ranks(const CostMatrix& c)
      : orders(preference_orders(c)),
        shift(at(c.rows()), 0),
        zeroed(at(c.rows()), 0),
        ones(at(c.cols())) {
    if (c.cols() == 0) return;
    for (int i = 0; i < c.rows(); ++i) ones[at(orders[at(i)][0])].push_back(i);
  }
  int one_of(int i) const {  // column of row i's 1, or -1
    const int s = shift[at(i)];
    if (zeroed[at(i)] || s >= static_cast<int>(orders[at(i)].size())) return -1;
    return orders[at(i)][at(s)];
  }
  void remove_one(int i) {
    const int j = one_of(i);
    if (j < 0) return;
    auto& v = ones[at(j)];
    v.erase(std::find(v.begin(), v.end(), i));
  }
  void add_one(int i) {
    const int j = one_of(i);
    if (j < 0) return;
    auto& v = ones[at(j)];
    v.insert(std::lower_bound(v.begin(), v.end(), i), i);
  }
  void shift_down(int i) {  // every entry minus 1, those reaching 0 stay 0
    remove_one(i);
    ++shift[at(i)];
    add_one(i);
  }
  void zero_out(int i) {
    remove_one(i);
    zeroed[at(i)] = 1;
  }
  Assignment assignment() const {
    Assignment a(shift.size(), -1);
    for (int i = 0; i < static_cast<int>(shift.size()); ++i) a[at(i)] = one_of(i);
    return a;
  }
};

// Generous bound on loop iterations; exceeding it is a bug (both loops provably terminate:
// every conflict moves a loser one step down its list, at most n*m moves in all).
long long visit_limit(const CostMatrix& c) {
  const long long n = c.rows(), m = c.cols();
  return (n * m + 2) * (m + 1) * 2 + 16;
}

}  // namespace

Assignment column_decided_thesis(const CostMatrix& costs, long long* column_visits) {
  costs.check_finite();
  const int n = costs.rows(), m = costs.cols();
  // TaskDecision: int arithmetic. ResolveConflicts: (rowSize - prefSize <= 0) in unsigned,
  // true only when equal, and then rowSize == prefSize: its `needed` is always m.
  const int needed = (n - m <= 0) ? n : m;
  const int needed_in_resolve = m;
  // DetermineClosest sorts the PREF pairs by key string and indexes the result by column.
  std::vector<int> key_order(at(m));
  std::iota(key_order.begin(), key_order.end(), 0);
  std::sort(key_order.begin(), key_order.end(),
            [](int a, int b) { return "t" + std::to_string(a) < "t" + std::to_string(b); });

  Ranks r(costs);
  int decided = 0, cur_col = 0;
  long long visits = 0;
  const long long limit = visit_limit(costs);
  while (decided != needed) {
    if (++visits > limit) throw std::logic_error("column_decided_thesis: no termination");
    if (cur_col == 0) decided = 0;
    const std::vector<int> conflicted = r.ones[at(cur_col)];  // FindOnesInCol, ascending rows
    if (conflicted.size() > 1) {
      // DetermineClosest: strictly nearer replaces, so ties keep the earlier row.
      const int cmp = key_order[at(cur_col)];
      int closest = conflicted[0];
      for (std::size_t k = 1; k < conflicted.size(); ++k)
        if (costs.at(conflicted[k], cmp) < costs.at(closest, cmp)) closest = conflicted[k];
      ++decided;
      for (auto it = conflicted.rbegin(); it != conflicted.rend(); ++it) {
        if (*it == closest) continue;
        if (decided != needed_in_resolve)
          r.shift_down(*it);
        else
          r.zero_out(*it);
      }
    } else if (conflicted.size() == 1) {
      ++decided;
    }
    ++cur_col;
    if (cur_col >= m) cur_col = 0;
  }
  if (column_visits) *column_visits = visits;
  return r.assignment();
}

Assignment column_decided_corrected(const CostMatrix& costs, long long* column_visits) {
  costs.check_finite();
  const int m = costs.cols();
  Ranks r(costs);
  long long visits = 0;
  const long long limit = visit_limit(costs);
  bool conflict = m > 0;
  while (conflict) {
    conflict = false;
    for (int col = 0; col < m; ++col) {
      if (++visits > limit) throw std::logic_error("column_decided_corrected: no termination");
      const std::vector<int> claim = r.ones[at(col)];
      if (claim.size() < 2) continue;
      conflict = true;
      int closest = claim[0];
      for (std::size_t k = 1; k < claim.size(); ++k)
        if (costs.at(claim[k], col) < costs.at(closest, col)) closest = claim[k];
      for (int row : claim)
        if (row != closest) r.shift_down(row);
    }
  }
  if (column_visits) *column_visits = visits;
  return r.assignment();
}

Solution ColumnDecidedAllocator::solve(const CostMatrix& costs) {
  Solution s;
  long long visits = 0;
  s.assignment = corrected_ ? column_decided_corrected(costs, &visits)
                            : column_decided_thesis(costs, &visits);
  s.iterations = static_cast<int>(visits);
  return s;
}

}  // namespace garcia::alloc
