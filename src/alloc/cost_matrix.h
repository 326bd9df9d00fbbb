// The allocation problem and its answer: an n robots x m targets cost matrix (row i = robot i,
// column j = target j) and an assignment (per robot, a target index or -1).
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

namespace garcia::alloc {

// Per robot (row), the target (column) it is given, or -1 for none.
using Assignment = std::vector<int>;

// A dense row-major matrix of costs (double). Rows = robots, columns = targets. Stored as an
// Eigen matrix, so numeric code (and language bindings: NumPy's default layout is row-major
// too) can use it in place without a copy.
class CostMatrix {
 public:
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  CostMatrix() = default;                             // 0 x 0
  CostMatrix(int rows, int cols, double fill = 0.0);  // rows x cols, every entry `fill`
  static CostMatrix from_rows(const std::vector<std::vector<double>>& rows);  // throws if ragged
  explicit CostMatrix(Matrix m) : m_(std::move(m)) {}       // takes an Eigen matrix as it is
  int rows() const { return static_cast<int>(m_.rows()); }  // number of robots n
  int cols() const { return static_cast<int>(m_.cols()); }  // number of targets m
  double at(int i, int j) const { return m_(i, j); }        // cost of robot i to target j
  double& at(int i, int j) { return m_(i, j); }             // mutable entry
  std::span<const double> row(int i) const;                 // robot i's costs, in target order
  std::span<double> row(int i);                             // mutable row
  std::span<const double> data() const {                    // all entries, row-major
    return {m_.data(), static_cast<std::size_t>(m_.size())};
  }
  const Matrix& matrix() const { return m_; }  // the Eigen matrix itself
  CostMatrix transposed() const;               // m x n
  void check_finite() const;  // throws std::invalid_argument naming the first NaN/inf entry

 private:
  Matrix m_;  // rows x cols, row-major
};

// True when no target appears twice, every entry is -1 or a column index, the size is `rows`
// and exactly min(rows, cols) robots hold a target.
bool is_valid(const Assignment& a, int rows, int cols);
// Why `a` is not valid ("" when it is): e.g. "target 2 given to robots 0 and 3".
std::string validity_problem(const Assignment& a, int rows, int cols);
// Sum of costs of the assigned pairs (entries of -1 add nothing). Asserts indices in range.
double total_cost(const CostMatrix& costs, const Assignment& a);

}  // namespace garcia::alloc
