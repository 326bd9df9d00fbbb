// `arena bench physics`: physics real-time factor and peak memory with N robots driving
// squares on the open arena, all sensors on (edge detectors every tick, IR rangers at their
// rate). Prints rtf=<sim s per wall s> and peak_rss_mb=<MB>.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>

#include "cli/commands.h"
#include "physics/demo_drive.h"
#include "physics/world.h"

namespace garcia::cli {
namespace {

struct BenchOptions {
  int robots = 4;                    // how many
  double seconds = 10;               // simulated seconds measured
  std::string arena = "open-40x40";  // arena
  std::string rays = "grid";         // grid (broad phase) or mujoco (mj_ray, O(N^2))
  int ranger_every = 4;              // ranger refresh, ticks
};

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

void run_bench(const BenchOptions& o) {
  if (o.robots < 1) throw CommandError(2, "--robots must be >= 1");
  if (!(o.seconds > 0)) throw CommandError(2, "--seconds must be > 0");
  SceneSpec spec;
  spec.arena = o.arena;
  spec.robots = spread_placements(
      read_arena_grid(resolve_arena_path(o.arena, default_models_dir())), o.robots);
  WorldConfig cfg;
  cfg.ray_mode = o.rays == "mujoco" ? RayMode::kMujoco : RayMode::kGrid;
  cfg.ranger_every = o.ranger_every;
  cfg.trajectory_period = 0;
  const auto t0 = std::chrono::steady_clock::now();
  World world(build_scene(spec), cfg);
  const double build_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<SquarePatrol> patrols(static_cast<size_t>(o.robots));
  const SimNanos end = from_seconds(o.seconds);
  const auto w0 = std::chrono::steady_clock::now();
  while (world.clock().now() < end) {
    for (int i = 0; i < o.robots; ++i) patrols[static_cast<size_t>(i)].update(world.body(i));
    world.tick();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const WorldStats st = world.stats();
  std::printf(
      "robots=%d arena=%s rays=%s ranger_every=%d sim_s=%.2f wall_s=%.3f build_s=%.3f "
      "nv=%d ngeom=%d nconmax=%d njmax=%d ray_casts=%llu ray_geom_tests=%llu "
      "collisions=%zu mujoco_warnings=%d\n",
      o.robots, o.arena.c_str(), o.rays.c_str(), o.ranger_every, st.sim_s, wall, build_s,
      world.model()->nv, world.model()->ngeom, world.model()->nconmax, world.model()->njmax,
      static_cast<unsigned long long>(st.ray_casts),
      static_cast<unsigned long long>(st.ray_geom_tests), world.collisions().size(),
      st.mujoco_warnings);
  std::printf("rtf=%.2f\npeak_rss_mb=%.1f\n", st.sim_s / wall, peak_rss_mb());
}

}  // namespace

CLI::App* add_bench_physics_command(CLI::App& bench) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "physics", "Physics real-time factor and peak memory, N robots driving, all sensors on");
  cmd->add_option("--robots", opts->robots, "number of robots")->capture_default_str();
  cmd->add_option("--seconds", opts->seconds, "simulated seconds to measure")
      ->capture_default_str();
  cmd->add_option("--arena", opts->arena, "arena name or file")->capture_default_str();
  cmd->add_option("--rays", opts->rays, "grid (broad phase) or mujoco (mj_ray, every geom)")
      ->capture_default_str()
      ->check(CLI::IsMember({"grid", "mujoco"}));
  cmd->add_option("--ranger-every", opts->ranger_every, "IR ranger refresh period, control ticks")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->callback([opts] { run_bench(*opts); });
  return cmd;
}

}  // namespace garcia::cli
