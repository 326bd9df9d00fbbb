#include "alloc/cost_matrix.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace garcia::alloc {

CostMatrix::CostMatrix(int rows, int cols, double fill) {
  if (rows < 0 || cols < 0) throw std::invalid_argument("cost matrix size must not be negative");
  m_ = Matrix::Constant(rows, cols, fill);
}

CostMatrix CostMatrix::from_rows(const std::vector<std::vector<double>>& rows) {
  const int n = static_cast<int>(rows.size());
  const int m = n == 0 ? 0 : static_cast<int>(rows[0].size());
  CostMatrix c(n, m);
  for (int i = 0; i < n; ++i) {
    if (static_cast<int>(rows[i].size()) != m) {
      throw std::invalid_argument("cost matrix row " + std::to_string(i) + " has " +
                                  std::to_string(rows[i].size()) + " entries, row 0 has " +
                                  std::to_string(m) + ": every robot needs one cost per target");
    }
    std::copy(rows[i].begin(), rows[i].end(), c.row(i).begin());
  }
  return c;
}

std::span<const double> CostMatrix::row(int i) const {
  assert(i >= 0 && i < rows());
  return {m_.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(m_.cols()),
          static_cast<std::size_t>(m_.cols())};
}

std::span<double> CostMatrix::row(int i) {
  assert(i >= 0 && i < rows());
  return {m_.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(m_.cols()),
          static_cast<std::size_t>(m_.cols())};
}

CostMatrix CostMatrix::transposed() const {
  return CostMatrix(Matrix(m_.transpose()));
}

void CostMatrix::check_finite() const {
  if (m_.allFinite()) return;
  for (int i = 0; i < rows(); ++i)
    for (int j = 0; j < cols(); ++j)
      if (!std::isfinite(at(i, j)))
        throw std::invalid_argument("cost of robot " + std::to_string(i) + " to target " +
                                    std::to_string(j) + " is not a finite number");
}

std::string validity_problem(const Assignment& a, int rows, int cols) {
  if (static_cast<int>(a.size()) != rows)
    return "assignment has " + std::to_string(a.size()) + " entries for " + std::to_string(rows) +
           " robots";
  std::vector<int> holder(static_cast<std::size_t>(std::max(cols, 0)), -1);
  int pairs = 0;
  for (int i = 0; i < rows; ++i) {
    const int j = a[static_cast<std::size_t>(i)];
    if (j == -1) continue;
    if (j < 0 || j >= cols)
      return "robot " + std::to_string(i) + " has target " + std::to_string(j) + ", outside 0.." +
             std::to_string(cols - 1);
    int& h = holder[static_cast<std::size_t>(j)];
    if (h != -1)
      return "target " + std::to_string(j) + " given to robots " + std::to_string(h) + " and " +
             std::to_string(i);
    h = i;
    ++pairs;
  }
  const int want = std::min(rows, cols);
  if (pairs != want)
    return std::to_string(pairs) + " robots hold a target, " + std::to_string(want) + " should";
  return "";
}

bool is_valid(const Assignment& a, int rows, int cols) {
  return validity_problem(a, rows, cols).empty();
}

double total_cost(const CostMatrix& costs, const Assignment& a) {
  assert(static_cast<int>(a.size()) == costs.rows());
  double sum = 0;
  for (int i = 0; i < costs.rows(); ++i) {
    const int j = a[static_cast<std::size_t>(i)];
    if (j >= 0 && j < costs.cols()) sum += costs.at(i, j);
  }
  return sum;
}

}  // namespace garcia::alloc
