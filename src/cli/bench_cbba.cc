#include "cli/bench_cbba.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "alloc/cbba_runner.h"
#include "core/rng.h"

namespace garcia::cli {
namespace {

// n robots then n tasks at random points: robot-to-task and task-to-task distances.
std::pair<alloc::CostMatrix, alloc::CostMatrix> random_points(int n, double side, Rng& rng) {
  std::vector<double> p(static_cast<std::size_t>(4 * n));
  for (double& v : p) v = rng.uniform(0.0, side);
  auto dist = [&p](int a, int b) {
    return std::hypot(
        p[static_cast<std::size_t>(2 * a)] - p[static_cast<std::size_t>(2 * b)],
        p[static_cast<std::size_t>(2 * a + 1)] - p[static_cast<std::size_t>(2 * b + 1)]);
  };
  alloc::CostMatrix rt(n, n), tt(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      rt.at(i, j) = dist(i, n + j);
      tt.at(i, j) = dist(n + i, n + j);
    }
  return {rt, tt};
}

}  // namespace

void run_cbba_bench(const std::vector<int>& teams, int reps, std::uint64_t seed, double side) {
  for (int n : teams) {
    if (n < 1) continue;
    for (const std::string graph : {"full", "ring", "line"}) {
      const alloc::Adjacency g = graph == "full"   ? alloc::full_graph(n)
                                 : graph == "ring" ? alloc::ring_graph(n)
                                                   : alloc::line_graph(n);
      const int d = alloc::graph_diameter(g);
      for (int len : {1, 0}) {
        Rng rng(hash_tuple({seed, static_cast<std::uint64_t>(n), 3}));  // same problems per graph
        double rounds = 0, settled = 0, messages = 0, bytes = 0;
        int agreed = 0, free = 0;
        for (int r = 0; r < reps; ++r) {
          const auto [rt, tt] = random_points(n, side, rng);
          alloc::CbbaConfig c;
          c.bundle_length = len;
          const alloc::CbbaRun run = alloc::run_cbba(rt, tt, c, [&g](int) { return g; });
          rounds += run.rounds;
          settled += run.settled_round;
          messages += static_cast<double>(run.messages);
          bytes += static_cast<double>(run.bytes);
          agreed += run.converged && run.agreed;
          free += run.conflict_free;
        }
        std::printf(
            "cbba graph=%s robots=%d tasks=%d diameter=%d bundle_length=%s reps=%d "
            "mean_rounds=%.1f mean_settled_round=%.1f bound_tasks_x_diameter=%d "
            "mean_messages=%.0f mean_bytes=%.0f bytes_per_message=%.0f agreed=%d/%d "
            "conflict_free=%d/%d\n",
            graph.c_str(), n, n, d, len == 1 ? "1" : "unlimited", reps, rounds / reps,
            settled / reps, n * std::max(1, d), messages / reps, bytes / reps,
            messages > 0 ? bytes / messages : 0.0, agreed, reps, free, reps);
        std::fflush(stdout);
      }
    }
  }
}

}  // namespace garcia::cli
