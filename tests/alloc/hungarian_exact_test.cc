// Hungarian (src/alloc/hungarian.cc) at large n, against an independent exact
// solver written here: min-cost flow by successive shortest paths, each path found with SPFA
// (queue-based Bellman-Ford) on an explicit residual graph source -> robots -> targets -> sink.
// No potentials, no dual variables, nothing shared with the Jonker-Volgenant code under test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <vector>

#include "alloc/greedy.h"
#include "alloc/hungarian.h"
#include "core/rng.h"

namespace garcia::alloc {
namespace {

// Minimum total cost of assigning min(rows, cols) robots to distinct targets, and one such
// assignment, by min-cost flow. Edges are stored in pairs (e, e ^ 1 is the reverse).
struct FlowResult {
  double cost = 0;
  Assignment assignment;
};

FlowResult min_cost_flow_assignment(const CostMatrix& c) {
  const int n = c.rows(), m = c.cols();
  const int source = n + m, sink = n + m + 1, nodes = n + m + 2;
  std::vector<int> to, cap, head(static_cast<std::size_t>(nodes), -1), next;
  std::vector<double> cost;
  auto add_edge = [&](int u, int v, double w) {
    to.push_back(v), cap.push_back(1), cost.push_back(w);
    next.push_back(head[static_cast<std::size_t>(u)]);
    head[static_cast<std::size_t>(u)] = static_cast<int>(to.size()) - 1;
    to.push_back(u), cap.push_back(0), cost.push_back(-w);
    next.push_back(head[static_cast<std::size_t>(v)]);
    head[static_cast<std::size_t>(v)] = static_cast<int>(to.size()) - 1;
  };
  for (int i = 0; i < n; ++i) add_edge(source, i, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) add_edge(i, n + j, c.at(i, j));
  for (int j = 0; j < m; ++j) add_edge(n + j, sink, 0.0);

  const double inf = std::numeric_limits<double>::infinity();
  const int want = std::min(n, m);
  FlowResult r;
  for (int flow = 0; flow < want; ++flow) {
    std::vector<double> dist(static_cast<std::size_t>(nodes), inf);
    std::vector<int> via(static_cast<std::size_t>(nodes), -1);
    std::vector<char> queued(static_cast<std::size_t>(nodes), 0);
    std::deque<int> q;
    dist[static_cast<std::size_t>(source)] = 0;
    q.push_back(source);
    queued[static_cast<std::size_t>(source)] = 1;
    while (!q.empty()) {
      const int u = q.front();
      q.pop_front();
      queued[static_cast<std::size_t>(u)] = 0;
      for (int e = head[static_cast<std::size_t>(u)]; e != -1; e = next[static_cast<std::size_t>(e)]) {
        const auto ue = static_cast<std::size_t>(e);
        if (cap[ue] == 0) continue;
        const int v = to[ue];
        const double nd = dist[static_cast<std::size_t>(u)] + cost[ue];
        // A strict improvement beyond rounding noise, so equal-cost cycles cannot loop.
        if (nd < dist[static_cast<std::size_t>(v)] - 1e-12) {
          dist[static_cast<std::size_t>(v)] = nd;
          via[static_cast<std::size_t>(v)] = e;
          if (!queued[static_cast<std::size_t>(v)]) {
            queued[static_cast<std::size_t>(v)] = 1;
            q.push_back(v);
          }
        }
      }
    }
    EXPECT_LT(dist[static_cast<std::size_t>(sink)], inf) << "no augmenting path";
    for (int v = sink; v != source;) {
      const int e = via[static_cast<std::size_t>(v)];
      cap[static_cast<std::size_t>(e)] -= 1;
      cap[static_cast<std::size_t>(e ^ 1)] += 1;
      v = to[static_cast<std::size_t>(e ^ 1)];
    }
  }
  // Read the assignment off the saturated robot -> target edges and sum it from the matrix.
  r.assignment.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i)
    for (int e = head[static_cast<std::size_t>(i)]; e != -1; e = next[static_cast<std::size_t>(e)]) {
      const int v = to[static_cast<std::size_t>(e)];
      if (v >= n && v < n + m && (e % 2) == 0 && cap[static_cast<std::size_t>(e)] == 0) {
        r.assignment[static_cast<std::size_t>(i)] = v - n;
        r.cost += c.at(i, v - n);
      }
    }
  return r;
}

CostMatrix uniform_costs(Rng& rng, int n, int m) {
  CostMatrix c(n, m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) c.at(i, j) = rng.uniform(0.0, 100.0);
  return c;
}

// Robots and targets at random points of a 10 m x 10 m square; cost = Euclidean distance.
CostMatrix euclidean_costs(Rng& rng, int n, int m) {
  std::vector<double> rx, ry;
  for (int i = 0; i < n; ++i) rx.push_back(rng.uniform(0, 10)), ry.push_back(rng.uniform(0, 10));
  CostMatrix c(n, m);
  for (int j = 0; j < m; ++j) {
    const double tx = rng.uniform(0, 10), ty = rng.uniform(0, 10);
    for (int i = 0; i < n; ++i)
      c.at(i, j) = std::hypot(rx[static_cast<std::size_t>(i)] - tx,
                              ry[static_cast<std::size_t>(i)] - ty);
  }
  return c;
}

void expect_optimal(const CostMatrix& c, const char* what) {
  const Assignment a = hungarian_assignment(c);
  ASSERT_TRUE(is_valid(a, c.rows(), c.cols()))
      << what << ": " << validity_problem(a, c.rows(), c.cols());
  const FlowResult exact = min_cost_flow_assignment(c);
  ASSERT_TRUE(is_valid(exact.assignment, c.rows(), c.cols()))
      << what << " (reference): " << validity_problem(exact.assignment, c.rows(), c.cols());
  const double got = total_cost(c, a);
  EXPECT_NEAR(got, exact.cost, 1e-9 * std::max(1.0, std::abs(exact.cost)))
      << what << " " << c.rows() << "x" << c.cols();
}

// The reference itself must be exact: on a matrix whose optimum is known by construction.
TEST(HungarianExact, ReferenceSolverFindsAPlantedOptimum) {
  Rng rng(11);
  const int n = 60;
  CostMatrix c(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) c.at(i, j) = 1.0 + rng.uniform(0.0, 1.0);
  for (int i = 0; i < n; ++i) c.at(i, (i * 7) % n) = 0.5;  // a planted permutation of 0.5s
  const FlowResult r = min_cost_flow_assignment(c);
  EXPECT_NEAR(r.cost, 0.5 * n, 1e-12);
  for (int i = 0; i < n; ++i) EXPECT_EQ(r.assignment[static_cast<std::size_t>(i)], (i * 7) % n);
  // And it tells a merely good answer from the optimum: greedy is beaten at n = 200.
  const CostMatrix u = uniform_costs(rng, 200, 200);
  const double greedy = total_cost(u, greedy_assignment(u));
  EXPECT_GT(greedy, min_cost_flow_assignment(u).cost + 1.0);
}

TEST(HungarianExact, RandomSquare250And400) {
  Rng rng(2024);
  for (int n : {250, 400}) expect_optimal(uniform_costs(rng, n, n), "uniform");
}

TEST(HungarianExact, EuclideanSquare200And400) {
  Rng rng(77);
  for (int n : {200, 400}) expect_optimal(euclidean_costs(rng, n, n), "euclidean");
}

TEST(HungarianExact, RectangularBothWays) {
  Rng rng(5150);
  expect_optimal(uniform_costs(rng, 300, 200), "uniform wide-n");
  expect_optimal(uniform_costs(rng, 200, 300), "uniform wide-m");
  expect_optimal(euclidean_costs(rng, 300, 220), "euclidean wide-n");
  expect_optimal(euclidean_costs(rng, 220, 300), "euclidean wide-m");
}

// Integer costs in a small range: many equal optima, where tie handling goes wrong first.
TEST(HungarianExact, ManyTiesAt250) {
  Rng rng(9);
  CostMatrix c(250, 250);
  for (int i = 0; i < 250; ++i)
    for (int j = 0; j < 250; ++j) c.at(i, j) = static_cast<double>(rng.uniform_int(0, 5));
  expect_optimal(c, "ties");
}

}  // namespace
}  // namespace garcia::alloc
