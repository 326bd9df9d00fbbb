// The Jonker-Volgenant solver as it was before the row scans were vectorised (todo-list
// Dijkstra with indirect column access, padding for fewer rows than columns), kept as a
// reference for the tests: a second, differently structured exact solver at sizes brute
// force cannot reach.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "alloc/cost_matrix.h"
#include "alloc/index.h"

namespace garcia::alloc::testing {

namespace jv_reference_detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

inline std::vector<int> solve_square(const double* c, int n) {
  std::vector<int> x(at(n), -1), y(at(n), -1);
  if (n == 0) return x;
  if (n == 1) return {0};
  std::vector<double> v(at(n), kInf);
  auto row = [&](int i) { return c + at(i) * at(n); };

  // 1. Column reduction: v_j = min_i c_ij; give column j to its minimum row if that is free
  // (columns taken from the last, as the method does).
  std::vector<int> argmin(at(n), 0);
  for (int i = 0; i < n; ++i) {
    const double* ci = row(i);
    for (int j = 0; j < n; ++j)
      if (ci[j] < v[at(j)]) {
        v[at(j)] = ci[j];
        argmin[at(j)] = i;
      }
  }
  for (int j = n - 1; j >= 0; --j) {
    const int i = argmin[at(j)];
    if (x[at(i)] == -1) {
      x[at(i)] = j;
      y[at(j)] = i;
    }
  }
  // 2. Reduction transfer: lower v of an assigned row's column until the row's reduced cost
  // there equals its second smallest, so other rows find that column dearer.
  std::vector<int> free_rows;
  for (int i = 0; i < n; ++i) {
    const int j1 = x[at(i)];
    if (j1 == -1) {
      free_rows.push_back(i);
      continue;
    }
    const double* ci = row(i);
    double mu = kInf;
    for (int j = 0; j < n; ++j)
      if (j != j1) mu = std::min(mu, ci[j] - v[at(j)]);
    v[at(j1)] = ci[j1] - mu;
  }
  // 3. Augmenting row reduction, twice: a free row takes its cheapest column j1, lowering v_j1
  // so that j1 ties with its second cheapest; a row it displaces continues at once (or, when
  // the two were already tied, in the next pass).
  // The chains of displaced rows can be long (Euclidean costs: hundreds of steps per row);
  // past ~4 steps per row a shortest augmenting path settles a row more cheaply.
  const long long step_limit = 4LL * n;
  for (int pass = 0; pass < 2 && !free_rows.empty(); ++pass) {
    std::vector<int> next;
    long long steps = 0;
    for (int start : free_rows) {
      int i = start;
      while (i >= 0) {
        if (++steps > step_limit) {  // leave the rest to the augmentation
          next.push_back(i);
          break;
        }
        const double* ci = row(i);
        double u1 = kInf, u2 = kInf;
        int j1 = -1, j2 = -1;
        for (int j = 0; j < n; ++j) {
          const double h = ci[j] - v[at(j)];
          if (h < u2) {
            if (h < u1) {
              u2 = u1;
              j2 = j1;
              u1 = h;
              j1 = j;
            } else {
              u2 = h;
              j2 = j;
            }
          }
        }
        int i0 = y[at(j1)];
        const bool strict = u1 < u2;
        if (strict) {
          v[at(j1)] -= u2 - u1;
        } else if (i0 >= 0) {
          j1 = j2;
          i0 = y[at(j2)];
        }
        x[at(i)] = j1;
        y[at(j1)] = i;
        i = -1;
        if (i0 >= 0) {
          x[at(i0)] = -1;
          if (strict)
            i = i0;
          else
            next.push_back(i0);
        }
      }
    }
    free_rows.swap(next);
  }
  // 4. Shortest augmenting paths (Dijkstra on reduced costs) for the rows still free.
  std::vector<double> d(at(n));
  std::vector<int> pred(at(n)), cols(at(n));
  for (int f : free_rows) {
    const double* cf = row(f);
    for (int j = 0; j < n; ++j) {
      d[at(j)] = cf[j] - v[at(j)];
      pred[at(j)] = f;
      cols[at(j)] = j;
    }
    // cols[0, low): scanned; cols[low, up): at the current minimum distance, to scan;
    // cols[up, n): not reached yet.
    int low = 0, up = 0, last = 0, end = -1;
    double mn = 0;
    while (end < 0) {
      if (low == up) {  // collect the columns at the next smallest distance
        last = low;
        mn = d[at(cols[at(up++)])];
        for (int k = up; k < n; ++k) {
          const int j = cols[at(k)];
          const double h = d[at(j)];
          if (h <= mn) {
            if (h < mn) {
              up = low;
              mn = h;
            }
            cols[at(k)] = cols[at(up)];
            cols[at(up++)] = j;
          }
        }
        for (int k = low; k < up; ++k)
          if (y[at(cols[at(k)])] < 0) {
            end = cols[at(k)];
            break;
          }
        if (end >= 0) break;
      }
      const int j1 = cols[at(low++)];
      const int i = y[at(j1)];
      const double* ci = row(i);
      const double u1 = ci[j1] - v[at(j1)] - mn;
      for (int k = up; k < n; ++k) {
        const int j = cols[at(k)];
        const double h = ci[j] - v[at(j)] - u1;
        if (h < d[at(j)]) {
          d[at(j)] = h;
          pred[at(j)] = i;
          if (h == mn) {
            if (y[at(j)] < 0) {
              end = j;
              break;
            }
            cols[at(k)] = cols[at(up)];
            cols[at(up++)] = j;
          }
        }
      }
    }
    for (int k = 0; k < last; ++k) {
      const int j = cols[at(k)];
      v[at(j)] += d[at(j)] - mn;
    }
    for (int j = end;;) {  // flip the path
      const int i = pred[at(j)];
      y[at(j)] = i;
      const int prev = x[at(i)];
      x[at(i)] = j;
      j = prev;
      if (i == f) break;
    }
  }
  return x;
}

}  // namespace jv_reference_detail

// Optimal assignment of a rows x cols matrix (rows > cols solved transposed).
inline Assignment jv_reference_assignment(const CostMatrix& costs) {
  const int n = costs.rows(), m = costs.cols();
  if (n == 0) return {};
  if (m == 0) return Assignment(at(n), -1);
  if (n > m) {
    const Assignment tx = jv_reference_assignment(costs.transposed());
    Assignment a(at(n), -1);
    for (int j = 0; j < m; ++j) a[at(tx[at(j)])] = j;
    return a;
  }
  std::vector<double> padded(at(m) * at(m), 0.0);  // rows n..m-1: dummies of cost 0
  std::copy(costs.data().begin(), costs.data().end(), padded.begin());
  std::vector<int> x = jv_reference_detail::solve_square(padded.data(), m);
  x.resize(at(n));
  return x;
}

}  // namespace garcia::alloc::testing
