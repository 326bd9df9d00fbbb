// The physics benchmark shared by `arena bench physics` and bench/physics_bench: N robots
// driving squares on an arena with all sensors on (edge detectors every tick, IR rangers at
// their rate), timed in wall and CPU seconds.
#pragma once

#include <cstdint>
#include <string>

#include "physics/ray_caster.h"
#include "physics/scene_builder.h"
#include "physics/tile_set.h"

namespace garcia::cli {

struct PhysicsBenchOptions {
  int robots = 4;                                             // how many
  double seconds = 10;                                        // simulated seconds measured
  std::string arena = "open-40x40";                           // arena name or file
  RayMode rays = RayMode::kGrid;                              // broad phase or mj_ray
  int ranger_every = 4;                                       // IR ranger refresh, control ticks
  WheelDrive wheels = WheelDrive::kAppliedTorque;             // wheel motors
  int extra_contacts = SceneSpec{}.extra_contacts_per_robot;  // constraint budget per robot
  std::string models_dir;                                     // empty = default_models_dir()
  std::string tiles = "auto";                                 // "1", "auto" or "COLSxROWS"
  int threads = 1;                                            // threads stepping the tiles
  int tile_spare = TileConfig{}.spare;                        // parked slots a tile keeps
};

struct PhysicsBenchResult {
  double sim_s = 0;                  // simulated seconds
  double wall_s = 0;                 // wall seconds stepping
  double cpu_s = 0;                  // CPU seconds stepping (this process)
  double build_s = 0;                // wall seconds composing, compiling and allocating
  double rtf = 0;                    // sim_s / wall_s
  double rtf_cpu = 0;                // sim_s / cpu_s (= rtf on an idle machine)
  double peak_rss_mb = 0;            // peak resident memory of the process, MB
  int nv = 0, ngeom = 0;             // model size
  int nconmax = 0, njmax = 0;        // constraint budget
  int nu = 0;                        // actuators (0 when the World drives the wheels itself)
  int maxuse_con = 0;                // most contacts in any step
  int maxuse_efc = 0;                // most constraint rows in any step
  double data_mb = 0;                // mjData's buffer and stack, MB
  std::uint64_t ray_casts = 0;       // rays cast
  std::uint64_t ray_geom_tests = 0;  // narrow-phase ray tests
  std::size_t collisions = 0;        // collision episodes recorded
  int mujoco_warnings = 0;           // should be 0
  TileStats tiles;                   // tiles, slots, ghosts, handovers (1 tile: sizes only)
  std::string layout;                // the tiles, described ("1 x 1 tiles of ...")
};

PhysicsBenchResult run_physics_bench(const PhysicsBenchOptions& o);  // builds, runs, measures

}  // namespace garcia::cli
