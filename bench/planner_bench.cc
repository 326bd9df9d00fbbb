// Google Benchmark: planning time of the map-aware planners. astar: one plan corner to corner
// of a 100 x 100 map with a wall across it (one gap); prioritized: a team of 8 robots on the
// thesis's 10 x 8 map and of 100 robots on an empty 40 x 40 map, seeded starts and targets.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "plan/astar_planner.h"
#include "plan/prioritized_planner.h"
#include "core/rng.h"
#include "net/address.h"

namespace {

using namespace garcia;
using namespace garcia::plan;

maps::OccupancyMap open_map(int rows, int cols) {
  maps::OccupancyMap m;
  m.rows = rows;
  m.cols = cols;
  m.cells.assign(static_cast<size_t>(rows * cols), 0);
  m.why.assign(static_cast<size_t>(rows * cols), "");
  m.moves.assign(static_cast<size_t>(rows * cols * maps::kCompassMoves), 0);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      for (int k = 0; k < maps::kCompassMoves; ++k) {
        const garcia::Cell to{r + maps::kMoveDRow[static_cast<size_t>(k)],
                           c + maps::kMoveDCol[static_cast<size_t>(k)]};
        if (!m.inside(to)) m.moves[static_cast<size_t>((r * cols + c) * maps::kCompassMoves + k)] = 1;
      }
    }
  }
  return m;
}

void AStar100x100(benchmark::State& state) {
  maps::OccupancyMap m = open_map(100, 100);
  for (int r = 0; r < 99; ++r) m.cells[static_cast<size_t>(r * 100 + 50)] = 1;  // wall, gap at 99
  plan::PlanRequest req;
  req.grid = maps::GridSpec{100, 100, 0.5};
  req.start = {0, 0};
  req.target = {0, 99};
  req.occupancy = &m;
  const plan::AStarPlanner planner;
  for (auto _ : state) benchmark::DoNotOptimize(planner.plan(req));
}
BENCHMARK(AStar100x100)->Unit(benchmark::kMillisecond);

// n robots, distinct random starts and distinct random targets, robot i -> target i.
plan::TeamPlanRequest team(int rows, int cols, int n, std::uint64_t seed, const maps::OccupancyMap* m) {
  Rng rng(seed);
  std::vector<garcia::Cell> a, b;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) a.push_back({r, c});
  }
  b = a;
  auto draw = [&](std::vector<garcia::Cell>& pool) {
    const auto k =
        static_cast<size_t>(rng.uniform_int(0, static_cast<std::int64_t>(pool.size()) - 1));
    const garcia::Cell c = pool[k];
    pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(k));
    return c;
  };
  plan::TeamPlanRequest t;
  t.grid = maps::GridSpec{rows, cols, 0.5};
  t.occupancy = m;
  for (int i = 0; i < n; ++i) t.targets.push_back(draw(b));
  for (int i = 0; i < n; ++i) {
    plan::TeamMember mem;
    mem.address = net::loopback_robot_address(i);
    mem.start = draw(a);
    mem.target = i;
    t.members.push_back(mem);
  }
  return t;
}

void Prioritized(benchmark::State& state, int rows, int cols, int n) {
  const maps::OccupancyMap m = open_map(rows, cols);
  const plan::TeamPlanRequest t = team(rows, cols, n, 7, &m);
  const plan::PrioritizedPlanner planner;
  int fallbacks = 0;
  for (auto _ : state) {
    const auto plans = planner.plan_team(t);
    fallbacks = 0;
    for (const auto& p : plans) fallbacks += !p.why.empty();
  }
  state.counters["fallbacks"] = fallbacks;
}
BENCHMARK_CAPTURE(Prioritized, 8_robots_10x8, 10, 8, 8)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Prioritized, 100_robots_40x40, 40, 40, 100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
