// `arena bench render`: time per top-down frame on the composed default scene (the thesis
// 10x8 arena with 3 Garcias, 4 targets), paths growing frame by frame as in `--frames`.
// Prints one line per size: ms/frame (wall, mean and median) and CPU ms/frame.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "physics/scene_builder.h"
#include "render/png_io.h"
#include "render/render_size.h"
#include "render/top_down_renderer.h"

namespace garcia::cli {
namespace {

struct RenderBenchOptions {
  std::vector<std::string> sizes = {"640x480", "1280x960"};  // --size, repeatable
  int frames = 30;                                           // timed frames per size
  int samples = 0;                                           // anti-aliasing samples
  bool effects = false;                                      // MuJoCo shadows etc. on
  std::string arena = "thesis-10x8";                         // arena
  std::string png;                                           // write the last frame here
};

double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

// A grid path: North (row decreasing) to the target's row, then East or West to its column,
// at 0.2 m/s with 0.1 s samples; pivots in place at 1 rad/s.
std::vector<render::PoseSample> grid_path(const maps::GridSpec& g, Cell from, Cell to) {
  std::vector<render::PoseSample> out;
  double t = 0, x = g.cell_center_x(from.col), y = g.cell_center_y(from.row), yaw = maps::kYawNorth;
  out.push_back({t, x, y, yaw});
  for (const maps::Point2 p : {g.cell_center(to.row, from.col), g.cell_center(to.row, to.col)}) {
    const double len = std::hypot(p.x - x, p.y - y);
    if (len < 1e-9) continue;
    const double heading = std::atan2(p.y - y, p.x - x);
    const double turn = std::remainder(heading - yaw, 2 * std::numbers::pi);
    for (int i = 1, n = static_cast<int>(std::ceil(std::fabs(turn) / 0.1)); i <= n; ++i) {
      out.push_back({t += 0.1, x, y, yaw + turn * i / n});
    }
    yaw = heading;
    const double x0 = x, y0 = y;
    for (int i = 1, n = static_cast<int>(std::ceil(len / 0.02)); i <= n; ++i) {
      x = x0 + (p.x - x0) * i / n;
      y = y0 + (p.y - y0) * i / n;
      out.push_back({t += 0.1, x, y, yaw});
    }
  }
  return out;
}

void run_render_bench(const RenderBenchOptions& o) {
  if (o.frames < 1) throw CommandError(2, "--frames must be >= 1");
  SceneSpec spec;
  spec.arena = o.arena;
  const std::vector<Cell> starts = {{9, 1}, {9, 4}, {9, 6}};
  const std::vector<Cell> goals = {{2, 1}, {0, 5}, {4, 3}, {6, 7}};
  for (std::size_t i = 0; i < starts.size(); ++i) {
    RobotPlacement p;
    p.cell = starts[i];
    spec.robots.push_back(p);
  }
  const Scene scene = build_scene(spec);
  MjDataPtr data(mj_makeData(scene.model.get()));
  mj_forward(scene.model.get(), data.get());

  render::PathScene ps;
  ps.grid = scene.grid;
  ps.title = scene.arena_name + ": 3 robots, 4 targets";
  for (std::size_t i = 0; i < goals.size(); ++i)
    ps.targets.push_back({goals[i].row, goals[i].col, ""});
  double end = 0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    render::RobotTrack tr;
    tr.name = scene.robots[i].name;
    tr.body = mj_id2name(scene.model.get(), mjOBJ_BODY, scene.robots[i].body);
    tr.samples = grid_path(scene.grid, starts[i], goals[i]);
    end = std::max(end, tr.samples.back().t);
    ps.robots.push_back(tr);
  }

  for (const std::string& size_text : o.sizes) {
    render::RenderOptions ro;
    ro.size = render::parse_image_size(size_text);
    ro.samples = o.samples;
    ro.effects = o.effects;
    render::TopDownRenderer r(scene.model.get(), ro);
    render::RenderedFrame f = r.render(ps, data.get());  // warm-up: first-use costs
    std::vector<double> wall;
    const double c0 = cpu_ms();
    for (int k = 0; k < o.frames; ++k) {
      const double t = o.frames > 1 ? end * k / (o.frames - 1) : end;
      const auto w0 = std::chrono::steady_clock::now();
      f = r.render(ps, data.get(), t);
      wall.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count());
    }
    const double cpu = (cpu_ms() - c0) / o.frames;
    double mean = 0;
    for (double w : wall) mean += w / o.frames;
    std::sort(wall.begin(), wall.end());
    std::printf(
        "render size=%dx%d frames=%d samples=%d effects=%s ms_per_frame=%.2f median_ms=%.2f "
        "min_ms=%.2f cpu_ms_per_frame=%.2f\n",
        ro.size.width, ro.size.height, o.frames, ro.samples, ro.effects ? "on" : "off", mean,
        wall[wall.size() / 2], wall.front(), cpu);
    if (!o.png.empty()) render::write_png(o.png, f.image);
  }
}

}  // namespace

CLI::App* add_bench_render_command(CLI::App& bench) {
  auto opts = std::make_shared<RenderBenchOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "render", "Time per top-down frame (OSMesa, MuJoCo render + path overlay + read-back)");
  cmd->add_option("--size", opts->sizes, "picture size WxH; repeat for several")
      ->capture_default_str();
  cmd->add_option("--frames", opts->frames, "timed frames per size")->capture_default_str();
  cmd->add_option("--samples", opts->samples, "multisample anti-aliasing: 0, 2, 4 or 8")
      ->capture_default_str();
  cmd->add_flag("--effects", opts->effects,
                "keep MuJoCo's shadows, reflections and skybox (the renderer's defaults turn "
                "them off for top-down views)");
  cmd->add_option("--arena", opts->arena, "arena name or MJCF file")->capture_default_str();
  cmd->add_option("--png", opts->png, "write the last frame of each size to this PNG");
  cmd->callback([opts] { run_render_bench(*opts); });
  return cmd;
}

}  // namespace garcia::cli
