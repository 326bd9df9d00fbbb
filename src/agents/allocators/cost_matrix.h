// The allocation problem and its answer: an n robots x m targets cost matrix (row i = robot i,
// column j = target j) and an assignment (per robot, a target index or -1).
#pragma once

#include <span>
#include <string>
#include <vector>

namespace garcia::alloc {

// Per robot (row), the target (column) it is given, or -1 for none.
using Assignment = std::vector<int>;

// A dense row-major matrix of costs (double). Rows = robots, columns = targets.
class CostMatrix {
 public:
  CostMatrix() = default;                             // 0 x 0
  CostMatrix(int rows, int cols, double fill = 0.0);  // rows x cols, every entry `fill`
  static CostMatrix from_rows(const std::vector<std::vector<double>>& rows);  // throws if ragged
  int rows() const { return rows_; }                                          // number of robots n
  int cols() const { return cols_; }                                          // number of targets m
  double at(int i, int j) const { return data_[index(i, j)]; }  // cost of robot i to target j
  double& at(int i, int j) { return data_[index(i, j)]; }       // mutable entry
  std::span<const double> row(int i) const;                     // robot i's costs, in target order
  std::span<double> row(int i);                                 // mutable row
  const std::vector<double>& data() const { return data_; }     // all entries, row-major
  CostMatrix transposed() const;                                // m x n
  void check_finite() const;  // throws std::invalid_argument naming the first NaN/inf entry

 private:
  std::size_t index(int i, int j) const;  // asserts bounds
  int rows_ = 0;                          // n
  int cols_ = 0;                          // m
  std::vector<double> data_;              // rows_ * cols_ entries
};

// True when no target appears twice, every entry is -1 or a column index, the size is `rows`
// and exactly min(rows, cols) robots hold a target.
bool is_valid(const Assignment& a, int rows, int cols);
// Why `a` is not valid ("" when it is): e.g. "target 2 given to robots 0 and 3".
std::string validity_problem(const Assignment& a, int rows, int cols);
// Sum of costs of the assigned pairs (entries of -1 add nothing). Asserts indices in range.
double total_cost(const CostMatrix& costs, const Assignment& a);

}  // namespace garcia::alloc
