// Google Benchmark: allocator solve time on square problems with Euclidean costs between
// random points in a 100 x 100 cell map (n = 10, 100, 1000), and rounds/messages of the
// distributed allocators as counters; and the route allocators on n robots x m tasks (n = 10,
// m = 50 and n = 100, m = 300). `arena bench alloc` adds the side-by-side scipy run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "alloc/registry.h"
#include "core/rng.h"

namespace {

using garcia::Rng;
using garcia::alloc::AllocatorRegistry;
using garcia::alloc::CostMatrix;

const CostMatrix& problem(int n) {  // one fixed matrix per size
  static std::map<int, CostMatrix> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  Rng rng(garcia::hash_tuple({2024, static_cast<std::uint64_t>(n)}));
  std::vector<double> p(static_cast<std::size_t>(4 * n));
  for (double& v : p) v = rng.uniform(0.0, 100.0);
  CostMatrix c(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      c.at(i, j) = std::hypot(
          p[static_cast<std::size_t>(2 * i)] - p[static_cast<std::size_t>(2 * (n + j))],
          p[static_cast<std::size_t>(2 * i + 1)] - p[static_cast<std::size_t>(2 * (n + j) + 1)]);
  return cache.emplace(n, std::move(c)).first->second;
}

void solve(benchmark::State& state, const std::string& name) {
  AllocatorRegistry reg;
  auto solver = reg.make(name);
  const CostMatrix& c = problem(static_cast<int>(state.range(0)));
  garcia::alloc::Solution s;
  for (auto _ : state) {
    s = solver->solve(c);
    benchmark::DoNotOptimize(s.assignment.data());
  }
  state.counters["cost"] = garcia::alloc::total_cost(c, s.assignment);
  state.counters["valid"] = garcia::alloc::is_valid(s.assignment, c.rows(), c.cols());
  if (reg.find(name)->distributed) {
    state.counters["rounds"] = s.rounds;
    state.counters["messages"] = static_cast<double>(s.messages);
  }
}

// n robots and m tasks at random points of the same map; travel is the straight distance.
const garcia::alloc::RouteProblem& route_problem(int n, int m) {
  static std::map<std::pair<int, int>, garcia::alloc::RouteProblem> cache;
  auto it = cache.find({n, m});
  if (it != cache.end()) return it->second;
  Rng rng(garcia::hash_tuple({2025, static_cast<std::uint64_t>(n), static_cast<std::uint64_t>(m)}));
  std::vector<double> p(static_cast<std::size_t>(2 * (n + m)));
  for (double& v : p) v = rng.uniform(0.0, 100.0);
  auto dist = [&p](int a, int b) {  // between points a and b
    return std::hypot(
        p[static_cast<std::size_t>(2 * a)] - p[static_cast<std::size_t>(2 * b)],
        p[static_cast<std::size_t>(2 * a + 1)] - p[static_cast<std::size_t>(2 * b + 1)]);
  };
  garcia::alloc::RouteProblem rp{CostMatrix(n, m), CostMatrix(m, m)};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) rp.robot_task.at(i, j) = dist(i, n + j);
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) rp.task_task.at(a, b) = dist(n + a, n + b);
  return cache.emplace(std::make_pair(n, m), std::move(rp)).first->second;
}

void solve_routes(benchmark::State& state, const std::string& name) {
  AllocatorRegistry reg;
  auto solver = reg.make_routes(name);
  const auto& rp =
      route_problem(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  garcia::alloc::RouteSolution s;
  for (auto _ : state) {
    s = solver->solve(rp);
    benchmark::DoNotOptimize(s.routes.data());
  }
  state.counters["sum"] =
      garcia::alloc::routes_cost(rp, s.routes, garcia::alloc::RouteObjective::kSum);
  state.counters["makespan"] =
      garcia::alloc::routes_cost(rp, s.routes, garcia::alloc::RouteObjective::kMakespan);
  state.counters["rounds"] = s.rounds;
  state.counters["messages"] = static_cast<double>(s.messages);
}

void BM_SsiAuction(benchmark::State& s) {
  solve_routes(s, "ssi-auction");
}
void BM_GreedyOnline(benchmark::State& s) {
  solve_routes(s, "greedy-online");
}

void BM_Hungarian(benchmark::State& s) {
  solve(s, "hungarian");
}
void BM_Auction(benchmark::State& s) {
  solve(s, "auction");
}
void BM_Greedy(benchmark::State& s) {
  solve(s, "greedy");
}
void BM_ColumnDecided(benchmark::State& s) {
  solve(s, "column-decided");
}
void BM_ColumnDecidedCorrected(benchmark::State& s) {
  solve(s, "column-decided-corrected");
}
void BM_CoupledSelection(benchmark::State& s) {
  solve(s, "coupled-selection");
}

BENCHMARK(BM_Hungarian)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Auction)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Greedy)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ColumnDecided)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ColumnDecidedCorrected)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
// Every robot's instance integrates its row from the whole matrix: O(n^2 m) per round.
BENCHMARK(BM_CoupledSelection)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);
// Route allocators: {robots, tasks}.
BENCHMARK(BM_SsiAuction)->Args({10, 50})->Args({100, 300})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GreedyOnline)->Args({10, 50})->Args({100, 300})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
