// Jonker-Volgenant, written from the method's description (Jonker & Volgenant 1987, "A shortest
// augmenting path algorithm for dense and sparse linear assignment problems"): column
// reduction, reduction transfer, augmenting row reduction, then one Dijkstra shortest
// augmenting path per row still free. Invariant throughout, with column duals v: an assigned
// row's reduced cost c_ij - v_j is the smallest in its row; v only ever decreases.
//
// n rows <= m columns. Square problems start from the column reduction. With m > n the duals
// of columns left unassigned must stay 0 (and all v_j <= 0) for the optimum to hold, so the
// reductions that raise v are skipped and v starts at 0; row reduction and the shortest paths
// only lower v of columns that stay assigned, so the problem needs no padding rows.
//
// The shortest-path phase, where nearly all the time goes on spatial (Euclidean) costs, is one
// dense pass per settled column: relax_row() (hungarian_scan.h) lowers the tentative distances
// from that column's row and returns the next closest column in the same pass. Settled
// columns are excluded by setting their dual to -inf for the duration of the search.
//
// Forbidden pairs (+inf costs, forbidden.h): the reductions would subtract inf from inf, so a
// matrix with any skips them and starts every row free from zero duals; the shortest paths
// never take an inf entry (its distance stays +inf), and a feasible matrix (checked first)
// always has a finite augmenting path, so no forbidden pair is assigned and the optimum is the
// optimum over the allowed pairs.
#include "alloc/hungarian.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "alloc/forbidden.h"
#include "alloc/hungarian_scan.h"
#include "alloc/index.h"

namespace garcia::alloc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The solver's state: costs (n x m, row-major), duals, and the partial assignment.
struct Problem {
  const double* c;     // costs, row-major
  int n, m;            // rows <= columns
  std::vector<int> x;  // per row: its column or -1
  std::vector<int> y;  // per column: its row or -1
  std::vector<double> v;
  const double* row(int i) const { return c + at(i) * at(m); }
};

// Column reduction and reduction transfer (square only). Returns the rows left free.
std::vector<int> reduce_columns(Problem& p) {
  const int n = p.n;
  std::vector<int> argmin(at(n), 0);
  std::fill(p.v.begin(), p.v.end(), kInf);
  for (int i = 0; i < n; ++i) {  // v_j = min_i c_ij, row by row (contiguous)
    const double* ci = p.row(i);
    for (int j = 0; j < n; ++j)
      if (ci[j] < p.v[at(j)]) {
        p.v[at(j)] = ci[j];
        argmin[at(j)] = i;
      }
  }
  for (int j = n - 1; j >= 0; --j) {  // a column goes to its minimum row if that is free
    const int i = argmin[at(j)];
    if (p.x[at(i)] == -1) {
      p.x[at(i)] = j;
      p.y[at(j)] = i;
    }
  }
  // Reduction transfer: lower v of an assigned row's column until the row's reduced cost
  // there equals its second smallest, so other rows find that column dearer.
  std::vector<int> free_rows;
  for (int i = 0; i < n; ++i) {
    const int j1 = p.x[at(i)];
    if (j1 == -1) {
      free_rows.push_back(i);
      continue;
    }
    const double* ci = p.row(i);
    double mu = kInf;
    for (int j = 0; j < n; ++j)
      if (j != j1) mu = std::min(mu, ci[j] - p.v[at(j)]);
    p.v[at(j1)] = ci[j1] - mu;
  }
  return free_rows;
}

// Augmenting row reduction, twice: a free row takes its cheapest column j1, lowering v_j1 so
// that j1 ties with its second cheapest; a row it displaces continues at once (or, when the
// two were already tied, in the next pass). The chains of displaced rows are long on
// Euclidean costs (hundreds of steps per row); past about one step per row a shortest
// augmenting path settles a row more cheaply (measured: `arena bench alloc`).
std::vector<int> reduce_rows(Problem& p, std::vector<int> free_rows) {
  const int m = p.m;
  const long long step_limit = p.n;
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
        const double* ci = p.row(i);
        double u1 = kInf, u2 = kInf;
        int j1 = -1, j2 = -1;
        for (int j = 0; j < m; ++j) {
          const double h = ci[j] - p.v[at(j)];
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
        int i0 = p.y[at(j1)];
        const bool strict = u1 < u2;
        if (strict) {
          p.v[at(j1)] -= u2 - u1;
        } else if (i0 >= 0) {
          j1 = j2;
          i0 = p.y[at(j2)];
        }
        p.x[at(i)] = j1;
        p.y[at(j1)] = i;
        i = -1;
        if (i0 >= 0) {
          p.x[at(i0)] = -1;
          if (strict)
            i = i0;
          else
            next.push_back(i0);
        }
      }
    }
    free_rows.swap(next);
  }
  return free_rows;
}

// Shortest augmenting paths (Dijkstra on reduced costs), one per free row.
void augment(Problem& p, const std::vector<int>& free_rows) {
  const int m = p.m;
  std::vector<double> d(at(m));
  std::vector<int> pred(at(m));
  struct Settled {
    int j;     // column
    double v;  // its dual before the search
    double d;  // its distance
  };
  std::vector<Settled> settled;
  settled.reserve(at(m));
  for (int f : free_rows) {
    std::fill(d.begin(), d.end(), kInf);
    settled.clear();
    int j = relax_row(p.row(f), p.v.data(), 0.0, d.data(), pred.data(), f, m);
    double mn = 0;
    for (;;) {
      if (j < 0) throw std::logic_error("hungarian: no augmenting path");  // m > n: cannot be
      mn = d[at(j)];
      const int i = p.y[at(j)];
      if (i < 0) break;  // a free column: the path ends here
      const double u1 = (p.row(i)[j] - p.v[at(j)]) - mn;
      settled.push_back({j, p.v[at(j)], mn});
      p.v[at(j)] = -kInf;  // settled: relax_row() can no longer lower it
      d[at(j)] = kInf;     // nor return it as the minimum
      j = relax_row(p.row(i), p.v.data(), u1, d.data(), pred.data(), i, m);
    }
    for (const Settled& s : settled) p.v[at(s.j)] = s.v + (s.d - mn);
    for (int k = j;;) {  // flip the path
      const int i = pred[at(k)];
      p.y[at(k)] = i;
      const int prev = p.x[at(i)];
      p.x[at(i)] = k;
      k = prev;
      if (i == f) break;
    }
  }
}

// n <= m problem, row-major costs. Returns the column of every row. `forbidden`: some costs
// are +inf (no reductions).
std::vector<int> solve(const double* c, int n, int m, bool forbidden) {
  Problem p{c,
            n,
            m,
            std::vector<int>(at(n), -1),
            std::vector<int>(at(m), -1),
            std::vector<double>(at(m), 0.0)};
  if (n == 1 && m == 1) return {0};
  std::vector<int> free_rows;
  if (n == m && !forbidden) {
    free_rows = reduce_columns(p);
  } else {
    for (int i = 0; i < n; ++i) free_rows.push_back(i);
  }
  if (!forbidden) free_rows = reduce_rows(p, std::move(free_rows));
  augment(p, free_rows);
  return p.x;
}

}  // namespace

Assignment hungarian_assignment(const CostMatrix& costs) {
  check_no_nan_or_minus_inf(costs);
  const bool forbidden = has_forbidden_pairs(costs);
  if (forbidden) {
    const std::string why = infeasibility(costs);
    if (!why.empty()) throw std::invalid_argument(why);
  }
  const int n = costs.rows(), m = costs.cols();
  if (n == 0) return {};
  if (m == 0) return Assignment(at(n), -1);
  if (n > m) {  // fewer targets: solve for the targets, then invert
    const CostMatrix t = costs.transposed();
    const Assignment tx = hungarian_assignment(t);
    Assignment a(at(n), -1);
    for (int j = 0; j < m; ++j) a[at(tx[at(j)])] = j;
    return a;
  }
  return solve(costs.data().data(), n, m, forbidden);
}

Solution HungarianAllocator::solve(const CostMatrix& costs) {
  Solution s;
  s.assignment = hungarian_assignment(costs);
  return s;
}

}  // namespace garcia::alloc
