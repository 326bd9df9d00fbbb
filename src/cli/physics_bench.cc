#include "cli/physics_bench.h"

#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <stdexcept>
#include <vector>

#include "cli/demo_drive.h"
#include "physics/placements.h"
#include "physics/world.h"

namespace garcia::cli {
namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace

PhysicsBenchResult run_physics_bench(const PhysicsBenchOptions& o) {
  if (o.robots < 1) throw std::invalid_argument("robot count must be >= 1");
  if (!(o.seconds > 0)) throw std::invalid_argument("benchmark seconds must be > 0");
  if (o.extra_contacts < 0) throw std::invalid_argument("extra contacts must be >= 0");
  SceneSpec spec;
  spec.arena = o.arena;
  spec.models_dir = o.models_dir.empty() ? default_models_dir() : o.models_dir;
  spec.robots = spread_placements(arena_grid(o.arena, spec.models_dir), o.robots);
  spec.wheels = o.wheels;
  spec.extra_contacts_per_robot = o.extra_contacts;
  WorldConfig cfg;
  cfg.ray_mode = o.rays;
  cfg.ranger_every = o.ranger_every;
  cfg.trajectory_period = 0;
  cfg.tiles.layout = o.tiles;
  cfg.tiles.threads = o.threads;
  cfg.tiles.spare = o.tile_spare;
  const auto t0 = std::chrono::steady_clock::now();
  World world(spec, cfg);
  PhysicsBenchResult r;
  r.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<SquarePatrol> patrols(static_cast<size_t>(o.robots));
  const SimNanos end = from_seconds(o.seconds);
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  while (world.clock().now() < end) {
    for (int i = 0; i < o.robots; ++i) patrols[static_cast<size_t>(i)].update(world.body(i));
    world.tick();
  }
  r.cpu_s = cpu_seconds() - c0;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const WorldStats st = world.stats();
  r.sim_s = st.sim_s;
  r.rtf = r.sim_s / r.wall_s;
  r.rtf_cpu = r.sim_s / r.cpu_s;
  r.peak_rss_mb = peak_rss_mb();
  if (const TileSet* t = world.tiles()) {
    r.tiles = t->stats();
    r.layout = t->layout().describe();
    r.nv = r.tiles.nv;
    r.ngeom = world.model()->ngeom;
    r.nconmax = r.tiles.nconmax;
    r.njmax = r.tiles.njmax;
    r.nu = world.model()->nu;
    r.maxuse_con = r.tiles.maxuse_con;
    r.maxuse_efc = r.tiles.maxuse_efc;
    r.data_mb = r.tiles.data_mb;
    r.ray_casts = st.ray_casts;
    r.ray_geom_tests = st.ray_geom_tests;
    r.collisions = world.collisions().size();
    r.mujoco_warnings = st.mujoco_warnings;
    return r;
  }
  r.layout = TileLayout(world.grid(), 1, 1).describe();
  r.tiles.slots = o.robots;
  r.nv = world.model()->nv;
  r.ngeom = world.model()->ngeom;
  r.nconmax = world.model()->nconmax;
  r.njmax = world.model()->njmax;
  r.nu = world.model()->nu;
  r.maxuse_con = world.data()->maxuse_con;
  r.maxuse_efc = world.data()->maxuse_efc;
  r.data_mb = (static_cast<double>(world.data()->nbuffer) +
               static_cast<double>(world.data()->nstack) * sizeof(mjtNum)) /
              (1024.0 * 1024.0);
  r.ray_casts = st.ray_casts;
  r.ray_geom_tests = st.ray_geom_tests;
  r.collisions = world.collisions().size();
  r.mujoco_warnings = st.mujoco_warnings;
  return r;
}

}  // namespace garcia::cli
