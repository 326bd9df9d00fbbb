// Render: time per top-down frame at 640x480 and 1280x960 on the composed default scene (the
// thesis 10x8 arena, 3 Garcias placed at the ends of their paths, 4 targets), for the
// renderer's defaults (no shadows/reflections/skybox, no MSAA), with 4x MSAA, and
// with MuJoCo's effects on (the "default off-screen renderer" baseline). Target: 1280x960
// under 40 ms. Run: build/bench/render_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "physics/scene_builder.h"
#include "render/top_down_renderer.h"

namespace {

using garcia::Cell;
using garcia::render::PoseSample;

// North to the target's row, then East/West to its column; 0.1 s samples at 0.2 m/s.
std::vector<PoseSample> grid_path(const garcia::maps::GridSpec& g, Cell from, Cell to) {
  std::vector<PoseSample> out;
  double t = 0, x = g.cell_center_x(from.col), y = g.cell_center_y(from.row);
  out.push_back({t, x, y, garcia::maps::kYawNorth});
  for (const garcia::maps::Point2 p : {g.cell_center(to.row, from.col), g.cell_center(to.row, to.col)}) {
    const double len = std::hypot(p.x - x, p.y - y), yaw = std::atan2(p.y - y, p.x - x);
    const double x0 = x, y0 = y;
    for (int i = 1, n = static_cast<int>(std::ceil(len / 0.02)); i <= n; ++i) {
      x = x0 + (p.x - x0) * i / n;
      y = y0 + (p.y - y0) * i / n;
      out.push_back({t += 0.1, x, y, yaw});
    }
  }
  return out;
}

struct Fixture {
  garcia::Scene scene;
  garcia::MjDataPtr data;
  garcia::render::PathScene paths;
  double end = 0;
  Fixture() {
    garcia::SceneSpec spec;
    const std::vector<Cell> starts = {{9, 1}, {9, 4}, {9, 6}};
    const std::vector<Cell> goals = {{2, 1}, {0, 5}, {4, 3}, {6, 7}};
    for (Cell c : starts) {
      garcia::RobotPlacement p;
      p.cell = c;
      spec.robots.push_back(p);
    }
    scene = garcia::build_scene(spec);
    data.reset(mj_makeData(scene.model.get()));
    mj_forward(scene.model.get(), data.get());
    paths.grid = scene.grid;
    for (Cell c : goals) paths.targets.push_back({c.row, c.col, ""});
    for (std::size_t i = 0; i < starts.size(); ++i) {
      garcia::render::RobotTrack tr;
      tr.name = scene.robots[i].name;
      tr.body = mj_id2name(scene.model.get(), mjOBJ_BODY, scene.robots[i].body);
      tr.samples = grid_path(scene.grid, starts[i], goals[i]);
      end = std::max(end, tr.samples.back().t);
      paths.robots.push_back(tr);
    }
  }
};

// Args: width, height, samples, effects (0/1).
void BM_TopDownFrame(benchmark::State& state) {
  static Fixture fx;
  garcia::render::RenderOptions o;
  o.size = {static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
  o.samples = static_cast<int>(state.range(2));
  o.effects = state.range(3) != 0;
  garcia::render::TopDownRenderer r(fx.scene.model.get(), o);
  r.render(fx.paths, fx.data.get());
  int k = 0;
  for (auto _ : state) {
    const double t = fx.end * (k++ % 20) / 19.0;  // growing paths, as a frame sequence
    benchmark::DoNotOptimize(r.render(fx.paths, fx.data.get(), t).image.rgb.data());
  }
}
BENCHMARK(BM_TopDownFrame)
    ->ArgNames({"w", "h", "samples", "effects"})
    ->Args({640, 480, 4, 0})
    ->Args({1280, 960, 4, 0})
    ->Args({640, 480, 0, 0})
    ->Args({1280, 960, 0, 0})
    ->Args({1280, 960, 4, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
