// The arena cut into tiles (physics/tile_layout.h), each its own mjModel/mjData, so that the
// dense njmax x nv and njmax x njmax arrays MuJoCo 2.2.2 allocates per mjData grow with the
// robots of a tile, not of the arena, and tiles can be stepped on several cores at once.
//
// Every tile compiles the whole arena, its own robots' slots and ghost slots, each with
// `spare` more; a tile that needs more than it has is recompiled larger with every state
// copied (a parked slot costs about what a robot does, so tiles keep few). A robot is
// simulated (owned) by exactly one tile, the one its body is in; the other slots are parked
// far off the map and held still. A robot within `halo` metres of another tile is shown there
// as a ghost: a mocap body with its chassis and ray-visible geoms, posed before every step
// where its owner has it, so the tile's own robots collide with it and their rangers see it.
// A robot that leaves its tile by more than `kHandoverMargin` is handed to the tile it is in:
// its whole state (positions, velocities, warm start) is copied into a free slot there.
// Fidelity cost, only across a tile border: a robot pushes a ghost as it would an immovable
// body moving with the robot it stands for (each robot's response is computed in its own tile),
// so momentum is not exchanged between two robots that touch across a border.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "core/sim_time.h"
#include "physics/contact_monitor.h"
#include "physics/ray_caster.h"
#include "physics/scene_builder.h"
#include "physics/tile_layout.h"

namespace garcia {

struct TileConfig {
  std::string layout = "1";  // "1" (one model, the default), "auto" or "COLSxROWS"
  double halo = 1.0;         // m: robots this near a tile are ghosts in it (>= ranger reach)
  int spare = 4;             // parked slots (and ghost slots) a tile starts or regrows with
  int threads = 1;           // threads stepping the tiles (the World thread included)
};

struct TileStats {
  int tiles = 1;                // tiles in all
  int slots = 0;                // Garcia slots over all tiles (robots + parked)
  int ghost_slots = 0;          // ghost slots over all tiles
  int nv = 0;                   // dofs over all tiles
  int njmax = 0, nconmax = 0;   // constraint budget of the largest tile
  int regrown = 0;              // tiles recompiled larger so far
  int maxuse_con = 0;           // most contacts any tile used in a step
  int maxuse_efc = 0;           // most constraint rows any tile used in a step
  double data_mb = 0;           // all tiles' mjData buffers and stacks, MB
  std::uint64_t handovers = 0;  // robots handed between tiles so far
  int most_ghosts = 0;          // most ghosts any tile showed at once
};

class TileSet {
 public:
  static constexpr double kHandoverMargin = 0.1;  // m past a tile's edge before a handover

  // Composes one tile model for `spec` (its robots and arena), copies it per tile and places
  // the robots. Throws std::invalid_argument / std::runtime_error naming the problem.
  TileSet(const SceneSpec& spec, const TileLayout& layout, const TileConfig& config, RayMode rays);
  ~TileSet();

  int tiles() const { return static_cast<int>(tiles_.size()); }              // tiles in all
  int robots() const { return static_cast<int>(owner_.size()); }             // N
  const TileLayout& layout() const { return layout_; }                       // the cut
  const maps::GridSpec& grid() const { return grid_; }                             // the arena's grid
  const std::string& arena_name() const { return arena_name_; }              // arena file stem
  const mjModel* model(int t) const;                                         // tile t's model
  mjData* data(int t) const;                                                 // tile t's state
  RayCaster& rays(int t);                                                    // tile t's ray caster
  int owner(int robot) const { return owner_[static_cast<size_t>(robot)]; }  // its tile
  int slot(int robot) const { return slot_[static_cast<size_t>(robot)]; }    // its slot there
  RobotIds ids(int robot) const;  // its ids in its owner's model, with its own name and start

  void sync_ghosts();  // pose every ghost where its robot's owner has it
  void scan(ContactMonitor& contacts, SimNanos now) const;  // contacts and heights, all tiles
  // Hands robots over and shows or hides ghosts as the robots now stand; parked slots held
  // still. Returns the robots whose owner or owner's model changed (their bodies must be
  // rebound). Throws std::runtime_error if a tile cannot be recompiled (out of memory).
  std::vector<int> rebalance();

  Pose2 pose(int robot) const;  // ground truth, body origin (from the current kinematics)
  double z(int robot) const;    // height of the body origin
  TileStats stats() const;      // sizes and counters
  int warnings() const;         // MuJoCo warnings over all tiles

 private:
  struct Tile;
  void assign_slot(int t, int s, int robot);   // robot r now owned by tile t in slot s
  void free_slot(int t, int s);                // slot s of tile t parked
  void assign_ghost(int t, int j, int robot);  // robot shown as ghost j of tile t
  void free_ghost(int t, int j);               // ghost j parked
  int take_slot(int t);                        // a parked slot of tile t (grows it if none)
  int take_ghost(int t);                       // a parked ghost of tile t (grows it if none)
  // Tile t recompiled with `slots` and `ghosts` slots, every state and assignment kept.
  void grow(int t, int slots, int ghosts);
  std::unique_ptr<Tile> make_tile(int slots, int ghosts) const;  // compiled, all parked
  void park_slot(int t, int s) const;  // slot s of tile t put off the map, at rest

  TileLayout layout_;                         // the cut
  TileConfig config_;                         // parameters
  maps::GridSpec grid_;                             // arena grid
  std::string arena_name_;                    // arena stem
  std::vector<std::string> names_;            // robot names
  std::vector<Pose2> starts_;                 // robot start poses
  std::vector<std::unique_ptr<Tile>> tiles_;  // the tiles
  std::vector<int> owner_;                    // robot -> owning tile
  std::vector<int> slot_;                     // robot -> slot in its owner
  SceneSpec spec_;                            // the arena and options tiles compile from
  RayMode ray_mode_ = RayMode::kGrid;         // rays of every tile
  std::vector<int> regrow_;                   // robots owned by tiles recompiled this tick
  std::uint64_t handovers_ = 0;               // counter
  int most_ghosts_ = 0;                       // high-water mark
  int regrown_ = 0;                           // tiles recompiled
  int retired_warnings_ = 0;                  // warnings of tiles' data replaced by a regrowth
  int retired_con_ = 0, retired_efc_ = 0;     // their maxuse figures
};

}  // namespace garcia
