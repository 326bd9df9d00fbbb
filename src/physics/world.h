// The simulated world: owns the MuJoCo model and data, the robots' bodies, the simulated
// clock and the step order. One control tick (control_period, e.g. 10 ms) is, in this order:
//   1. gate: await_quiescence() (lockstep: every agent parked, no message in flight)
//   2. act: each body applies its inbox (queued behaviours, flush, place) and sets its motors
//   3. physics: control_period / timestep MuJoCo steps, each after the wheel servos set their
//      torques (GarciaBody::apply_motors); contacts and falls are scanned each step
//   4. sense: encoders, odometry, edge detectors every tick, IR rangers every ranger_every ticks;
//      behaviours finish (NORMAL, STALL, FALL, ranger...)
//   5. record: path length, MuJoCo warnings
//   6. clock: advance by control_period; then the trajectory sample (stamped with the new
//      time) and the tick callback (e.g. a renderer); then gate: release_tick(now)
// The World's methods are for the World thread, except request_stop(), clock() and the
// bodies' RobotHardware methods, which any thread may call.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <vector>

#include "core/lockstep_gate.h"
#include "core/sim_clock.h"
#include "physics/contact_monitor.h"
#include "physics/garcia_body.h"
#include "maps/grid.h"
#include "physics/ray_caster.h"
#include "physics/scene_builder.h"
#include "physics/step_pool.h"
#include "physics/tile_set.h"

namespace garcia {

struct WorldConfig {
  double control_period = 0.01;       // s per control tick; a whole multiple of the model timestep
  int ranger_every = 4;               // IR rangers refresh every k ticks (40 ms, ~GP2D12 rate)
  std::uint64_t seed = 1;             // seeds every robot's sensor noise
  RayMode ray_mode = RayMode::kGrid;  // broad phase (kGrid) or MuJoCo's mj_ray (baseline)
  BodyConfig body;                    // hardware parameters shared by all robots
  double trajectory_period = 0.1;     // s between trajectory samples; 0 = none
  double collision_gap = 0.1;         // s apart that separates two collision episodes
  double fall_drop = 0.05;            // m below the start height that counts as a fall
  TileConfig tiles;                   // one model (default), or the arena cut into tiles
};

// One trajectory sample of one robot.
struct TrajectorySample {
  SimNanos time = 0;  // sim time
  int robot = -1;     // robot index
  Pose2 truth;        // ground-truth pose (body origin = axle midpoint)
  Pose2 odometry;     // the robot's dead-reckoned pose
};

struct WorldStats {
  std::uint64_t ticks = 0;           // control ticks run
  std::uint64_t steps = 0;           // physics steps run
  double sim_s = 0;                  // simulated seconds
  double wall_s = 0;                 // wall seconds spent inside tick()
  std::uint64_t ray_casts = 0;       // rays cast
  std::uint64_t ray_geom_tests = 0;  // narrow-phase ray-geom tests
  int mujoco_warnings = 0;           // MuJoCo warnings raised (should be 0)
};

class World {
 public:
  // Takes the compiled scene. `gate` (not owned, may be null) couples the World to agent
  // threads; without one the World runs free.
  World(Scene scene, WorldConfig config = {}, LockstepGate* gate = nullptr);
  // Composes the scene itself: one model when config.tiles.layout is "1" (or "auto" picks one
  // tile), the same as World(build_scene(spec), ...); otherwise one model per tile
  // (physics/tile_set.h), which is how a scene too large for one mjData runs.
  World(const SceneSpec& spec, WorldConfig config, LockstepGate* gate = nullptr);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // The compiled model and its state (World thread); tiled: tile 0's.
  const mjModel* model() const { return tiles_ ? tiles_->model(0) : scene_.model.get(); }
  const mjData* data() const { return tiles_ ? tiles_->data(0) : data_.get(); }
  const TileSet* tiles() const { return tiles_.get(); }  // null with one model
  const maps::GridSpec& grid() const { return scene_.grid; }   // the arena's grid
  // Ids, arena name, MJCF; tiled: the grid, arena name and robots' names and starts only.
  const Scene& scene() const { return scene_; }
  const SimClock& clock() const { return clock_; }       // sim time, any thread

  int num_robots() const { return static_cast<int>(bodies_.size()); }      // N
  GarciaBody& body(int i) { return *bodies_.at(static_cast<size_t>(i)); }  // robot i
  RobotHardware& hardware(int i) { return body(i); }                       // as agents see it

  void tick();                   // one control tick (steps 1-6 above)
  void run_for(double seconds);  // ticks until `seconds` more sim time (or a stop)
  // Ticks until done() is true (checked after each tick), a stop, or max_seconds; returns done().
  bool run_until(const std::function<bool()>& done, double max_seconds);
  void request_stop();  // any thread: run_for/run_until return after this tick

  Pose2 true_pose(int i) const;  // ground truth, body origin (axle midpoint)
  double true_z(int i) const;    // ground-truth height of the body origin
  double path_length(int i) const { return path_.at(static_cast<size_t>(i)); }  // metres
  const std::vector<CollisionEvent>& collisions() const { return contacts_->collisions(); }
  const std::vector<FallEvent>& falls() const { return contacts_->falls(); }       // robots fallen
  const std::vector<TrajectorySample>& trajectory() const { return trajectory_; }  // samples
  WorldStats stats() const;                                                        // counters

  // Called on the World thread at the end of every tick (after the clock advances, before the
  // agents are released).
  void set_tick_callback(std::function<void(const World&)> cb) { on_tick_ = std::move(cb); }

 private:
  void init_one_model();     // data, rays and contact monitor of scene_'s one model
  void init();               // bodies, first readings, first sample (both constructors)
  void tick_tiled();         // steps 2-5 of tick() over the tiles
  void regroup();            // groups_ from the tiles' owners
  void sample_trajectory();  // append one sample per robot

  Scene scene_;                                      // model + grid + ids
  WorldConfig config_;                               // parameters
  LockstepGate* gate_;                               // may be null
  MjDataPtr data_;                                   // the state
  SimClock clock_;                                   // sim time
  SimNanos tick_ = 0;                                // control period, ns
  int substeps_ = 1;                                 // physics steps per tick
  std::vector<std::unique_ptr<GarciaBody>> bodies_;  // one per robot
  std::unique_ptr<TileSet> tiles_;                   // tiled: the tiles (else null)
  std::unique_ptr<StepPool> pool_;                   // tiled: threads stepping them
  std::vector<std::vector<int>> groups_;             // tiled: robots per owning tile
  std::unique_ptr<RayCaster> rays_;                  // one model: rangers' and edges' rays
  std::unique_ptr<ContactMonitor> contacts_;         // collisions and falls
  std::vector<double> path_;                         // per robot path length
  std::vector<Pose2> last_pose_;                     // per robot pose at the previous tick
  std::vector<TrajectorySample> trajectory_;         // samples so far
  SimNanos next_sample_ = 0;                         // next trajectory sample time
  std::uint64_t ticks_ = 0, steps_ = 0;              // counters
  std::chrono::steady_clock::duration wall_{};       // time spent in tick()
  std::atomic<bool> stop_{false};                    // request_stop()
  std::function<void(const World&)> on_tick_;        // optional observer
};

}  // namespace garcia
