// Physics benchmark (Google Benchmark): N robots driving squares on open-40x40 with all
// sensors on, for N = 4, 20, 100, 400, with the ray broad phase and with mj_ray.
// Counters: rtf (sim s per wall s), rtf_cpu (per CPU s), peak_rss_mb (whole process).
#include "cli/physics_bench.h"

#include <benchmark/benchmark.h>

namespace {

void BM_Physics(benchmark::State& state) {
  garcia::cli::PhysicsBenchOptions o;
  o.robots = static_cast<int>(state.range(0));
  o.rays = state.range(1) != 0 ? garcia::RayMode::kMujoco : garcia::RayMode::kGrid;
  o.seconds = o.robots >= 100 ? 2.0 : 5.0;
  garcia::cli::PhysicsBenchResult r;
  for (auto _ : state) r = garcia::cli::run_physics_bench(o);
  state.counters["rtf"] = r.rtf;
  state.counters["rtf_cpu"] = r.rtf_cpu;
  state.counters["peak_rss_mb"] = r.peak_rss_mb;
  state.SetLabel(state.range(1) != 0 ? "mj_ray" : "grid");
}

BENCHMARK(BM_Physics)
    ->ArgsProduct({{4, 20, 100, 400}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
