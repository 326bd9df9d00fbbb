// `arena bench physics`: physics real-time factor and peak memory with N robots driving
// squares on the open arena, all sensors on (edge detectors every tick, IR rangers at their
// rate). Prints rtf=<sim s per wall s>, rtf_cpu=<sim s per CPU s> and peak_rss_mb=<MB>.
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/physics_bench.h"

namespace garcia::cli {
namespace {

struct BenchCliOptions {
  PhysicsBenchOptions bench;      // what to run
  std::string rays = "grid";      // grid or mujoco
  std::string wheels = "torque";  // torque (the World's servo) or actuators (MuJoCo's)
};

void run_bench(BenchCliOptions o) {
  if (o.bench.robots < 1) throw CommandError(2, "--robots must be >= 1");
  if (!(o.bench.seconds > 0)) throw CommandError(2, "--seconds must be > 0");
  if (o.bench.extra_contacts < 0) throw CommandError(2, "--extra-contacts must be >= 0");
  o.bench.rays = o.rays == "mujoco" ? RayMode::kMujoco : RayMode::kGrid;
  o.bench.wheels =
      o.wheels == "actuators" ? WheelDrive::kMujocoActuators : WheelDrive::kAppliedTorque;
  if (o.bench.threads < 1 || o.bench.threads > 64)
    throw CommandError(2, "--threads must be 1 to 64");
  if (o.bench.tile_spare < 1 || o.bench.tile_spare > 1000) {
    throw CommandError(2, "--tile-spare must be 1 to 1000");
  }
  const PhysicsBenchResult r = run_physics_bench(o.bench);
  std::printf(
      "tiles=%d layout=\"%s\" threads=%d slots=%d ghost_slots=%d "
      "most_ghosts=%d handovers=%llu regrown=%d\n",
      r.tiles.tiles, r.layout.c_str(), o.bench.threads, r.tiles.slots, r.tiles.ghost_slots,
      r.tiles.most_ghosts, static_cast<unsigned long long>(r.tiles.handovers), r.tiles.regrown);
  std::printf(
      "robots=%d arena=%s rays=%s ranger_every=%d extra_contacts=%d sim_s=%.2f wall_s=%.3f "
      "cpu_s=%.3f "
      "build_s=%.3f wheels=%s nv=%d nu=%d ngeom=%d nconmax=%d njmax=%d maxuse_con=%d "
      "maxuse_efc=%d data_mb=%.1f ray_casts=%llu ray_geom_tests=%llu collisions=%zu "
      "mujoco_warnings=%d\n",
      o.bench.robots, o.bench.arena.c_str(), o.rays.c_str(), o.bench.ranger_every,
      o.bench.extra_contacts, r.sim_s, r.wall_s, r.cpu_s, r.build_s, o.wheels.c_str(), r.nv, r.nu,
      r.ngeom, r.nconmax, r.njmax, r.maxuse_con, r.maxuse_efc, r.data_mb,
      static_cast<unsigned long long>(r.ray_casts),
      static_cast<unsigned long long>(r.ray_geom_tests), r.collisions, r.mujoco_warnings);
  // rtf: simulated seconds per wall second; rtf_cpu: per CPU second of this process (equal on
  // an idle machine; higher than rtf when other programs share the cores).
  std::printf("rtf=%.2f\nrtf_cpu=%.2f\npeak_rss_mb=%.1f\n", r.rtf, r.rtf_cpu, r.peak_rss_mb);
}

}  // namespace

CLI::App* add_bench_physics_command(CLI::App& bench) {
  auto opts = std::make_shared<BenchCliOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "physics", "Physics real-time factor and peak memory, N robots driving, all sensors on");
  cmd->add_option("--robots", opts->bench.robots, "number of robots")->capture_default_str();
  cmd->add_option("--seconds", opts->bench.seconds, "simulated seconds to measure")
      ->capture_default_str();
  cmd->add_option("--arena", opts->bench.arena, "arena name or file")->capture_default_str();
  cmd->add_option("--rays", opts->rays, "grid (broad phase) or mujoco (mj_ray, every geom)")
      ->capture_default_str()
      ->check(CLI::IsMember({"grid", "mujoco"}));
  cmd->add_option("--wheels", opts->wheels,
                  "torque (the servo written as joint torque) or actuators (MuJoCo's velocity "
                  "actuators, an nu x nv moment matrix); same servo and gains")
      ->capture_default_str()
      ->check(CLI::IsMember({"torque", "actuators"}));
  cmd->add_option("--extra-contacts", opts->bench.extra_contacts,
                  "constraint budget: contacts per robot beyond its 3 with the floor (walls, "
                  "other robots); MuJoCo 2.2.2's memory grows as N^2 with it")
      ->capture_default_str();
  cmd->add_option("--ranger-every", opts->bench.ranger_every,
                  "IR ranger refresh period, control ticks")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--tiles", opts->bench.tiles,
                  "1 (one MuJoCo model), auto (one model up to 200 robots, above that tiles of "
                  "about 80 robots) or "
                  "COLSxROWS: the arena cut into tiles, each its own model, robots handed over "
                  "at the borders and shown to neighbours within 1 m as ghosts")
      ->capture_default_str();
  cmd->add_option("--threads", opts->bench.threads,
                  "threads stepping the tiles at once (this thread included); results do not "
                  "depend on it")
      ->capture_default_str();
  cmd->add_option("--tile-spare", opts->bench.tile_spare,
                  "parked robot slots a tile keeps for robots driving in (a tile that runs out "
                  "is recompiled larger; a parked slot costs about what a robot does)")
      ->capture_default_str();
  cmd->callback([opts] { run_bench(*opts); });
  return cmd;
}

}  // namespace garcia::cli
