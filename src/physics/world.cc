#include "physics/world.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/log.h"

namespace garcia {
namespace {

double yaw_of(const mjtNum* q) {  // q = (w, x, y, z)
  return std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
}

MjDataPtr make_data(const mjModel* m) {
  if (m == nullptr) throw std::invalid_argument("World needs a compiled scene (model is null)");
  // MuJoCo 2.2.2 sizes several constraint arrays densely whatever the Jacobian setting:
  // efc_J, efc_JT and their column indices (njmax x nv) and efc_AR (njmax x njmax); its buffer
  // size is an int, so it cannot exceed 2 GiB.
  const double dense_mb =
      (static_cast<double>(m->njmax) * m->nv * 24 + static_cast<double>(m->njmax) * m->njmax * 12 +
       static_cast<double>(m->nu) * m->nv * 8 + static_cast<double>(m->nstack) * sizeof(mjtNum)) /
      (1024.0 * 1024.0);
  MjDataPtr d(mj_makeData(m));
  if (!d) {
    char buf[512];
    std::snprintf(
        buf, sizeof buf,
        "MuJoCo could not allocate the simulation data: nv=%d dofs and a budget of "
        "njmax=%d constraint rows need about %.0f MB of dense arrays (njmax x nv, "
        "njmax x njmax, stack) and MuJoCo 2.2.2 allocates at most 2048 MB in one "
        "mjData; use fewer robots in one scene, or cut the arena into tiles (--tiles auto, "
        "scenario physics.tiles), each its own model",
        m->nv, m->njmax, dense_mb);
    throw std::runtime_error(buf);
  }
  return d;
}

}  // namespace

World::World(Scene scene, WorldConfig config, LockstepGate* gate)
    : scene_(std::move(scene)), config_(config), gate_(gate) {
  init_one_model();
  init();
}

void World::init_one_model() {
  data_ = make_data(scene_.model.get());
  rays_ =
      std::make_unique<RayCaster>(scene_.model.get(), data_.get(), scene_.robots, config_.ray_mode);
  contacts_ = std::make_unique<ContactMonitor>(scene_.model.get(), scene_.robots,
                                               config_.collision_gap, config_.fall_drop);
}

World::World(const SceneSpec& spec, WorldConfig config, LockstepGate* gate)
    : config_(config), gate_(gate) {
  const std::string models_dir = spec.models_dir.empty() ? default_models_dir() : spec.models_dir;
  const TileLayout layout =
      TileLayout::parse(config.tiles.layout, arena_grid(spec.arena, models_dir),
                        static_cast<int>(spec.robots.size()));
  if (layout.count() == 1) {
    scene_ = build_scene(spec);
    init_one_model();
  } else {
    tiles_ = std::make_unique<TileSet>(spec, layout, config.tiles, config.ray_mode);
    pool_ = std::make_unique<StepPool>(config.tiles.threads);
    scene_.grid = tiles_->grid();
    scene_.arena_name = tiles_->arena_name();
    std::vector<std::string> names;
    for (int i = 0; i < tiles_->robots(); ++i) {
      scene_.robots.push_back(tiles_->ids(i));
      names.push_back(scene_.robots.back().name);
    }
    contacts_ =
        std::make_unique<ContactMonitor>(std::move(names), config.collision_gap, config.fall_drop);
  }
  init();
}

void World::init() {
  const mjModel* m = model();
  const double ratio = config_.control_period / m->opt.timestep;
  substeps_ = static_cast<int>(std::lround(ratio));
  if (substeps_ < 1 || std::abs(ratio - substeps_) > 1e-6) {
    throw std::invalid_argument("control period " + std::to_string(config_.control_period) +
                                " s must be a whole multiple of the physics timestep " +
                                std::to_string(m->opt.timestep) + " s");
  }
  if (config_.ranger_every < 1) throw std::invalid_argument("ranger_every must be >= 1 tick");
  if (config_.trajectory_period < 0) {
    throw std::invalid_argument("trajectory period must be >= 0 s (0 = off)");
  }
  tick_ = from_seconds(config_.control_period);
  Rng root(config_.seed);
  for (size_t i = 0; i < scene_.robots.size(); ++i) {
    const int r = static_cast<int>(i);
    const mjModel* bm = tiles_ ? tiles_->model(tiles_->owner(r)) : m;
    bodies_.push_back(
        std::make_unique<GarciaBody>(bm, scene_.robots[i], r, config_.body, root.fork(i + 1)));
    // Tiled: its rays ignore its own slot of the tile's robots, not its index in the team.
    if (tiles_) bodies_.back()->rebind(bm, scene_.robots[i], tiles_->slot(r));
  }
  if (tiles_) {
    for (auto& b : bodies_) {
      const int t = tiles_->owner(b->index());
      b->post_step(tiles_->data(t), tiles_->rays(t), true, 0);  // initial readings
    }
    tiles_->scan(*contacts_, 0);
  } else {
    mj_forward(m, data_.get());
    rays_->update(data_.get());
    for (auto& b : bodies_) b->post_step(data_.get(), *rays_, true, 0);  // initial readings
    contacts_->scan(data_.get(), 0);
  }
  path_.assign(bodies_.size(), 0.0);
  for (int i = 0; i < num_robots(); ++i) last_pose_.push_back(true_pose(i));
  if (config_.trajectory_period > 0) sample_trajectory();
  next_sample_ = from_seconds(config_.trajectory_period);
}

World::~World() = default;

Pose2 World::true_pose(int i) const {
  if (tiles_) return tiles_->pose(i);
  const int b = scene_.robots.at(static_cast<size_t>(i)).body;
  const mjData* d = data_.get();
  return Pose2{d->xpos[3 * b], d->xpos[3 * b + 1], yaw_of(d->xquat + 4 * b)};
}

double World::true_z(int i) const {
  if (tiles_) return tiles_->z(i);
  return data_->xpos[3 * scene_.robots.at(static_cast<size_t>(i)).body + 2];
}

void World::sample_trajectory() {
  for (int i = 0; i < num_robots(); ++i) {
    trajectory_.push_back(TrajectorySample{clock_.now(), i, true_pose(i), bodies_[i]->odometry()});
  }
}

void World::tick() {
  if (gate_ != nullptr) gate_->await_quiescence();
  const auto wall0 = std::chrono::steady_clock::now();
  const SimNanos now = clock_.now();
  const SimNanos after = now + tick_;
  if (tiles_) {
    tick_tiled();
  } else {
    const mjModel* m = scene_.model.get();
    mjData* d = data_.get();
    const double dt = config_.control_period;
    for (auto& b : bodies_) b->pre_step(d, now, dt);
    const SimNanos step_ns = tick_ / substeps_;
    for (int s = 0; s < substeps_; ++s) {
      for (auto& b : bodies_) b->apply_motors(d);  // the wheel servos, from this step's speeds
      mj_step(m, d);
      ++steps_;
      contacts_->scan(d, now + (s + 1) * step_ns);
    }
    ++ticks_;
    const bool rangers_due = ticks_ % static_cast<std::uint64_t>(config_.ranger_every) == 0;
    // mj_step leaves positions one step ahead of the kinematics: refresh them for the sensors.
    mj_kinematics(m, d);
    if (rangers_due) rays_->update(d);
    for (auto& b : bodies_) b->post_step(d, *rays_, rangers_due, after);
  }
  for (int i = 0; i < num_robots(); ++i) {
    const Pose2 p = true_pose(i);
    path_[i] += std::hypot(p.x - last_pose_[i].x, p.y - last_pose_[i].y);
    last_pose_[i] = p;
  }
  const int ntiles = tiles_ ? tiles_->tiles() : 1;
  for (int t = 0; t < ntiles; ++t) {
    mjData* d = tiles_ ? tiles_->data(t) : data_.get();
    for (int w = 0; w < mjNWARNING; ++w) {
      if (d->warning[w].number > 0 && d->warning[w].lastinfo >= 0) {
        GARCIA_LOG(kWarn, "physics")
            << "MuJoCo warning " << w << " (" << d->warning[w].number << " times, info "
            << d->warning[w].lastinfo << ") at t=" << to_seconds(after) << " s"
            << (tiles_ ? " in tile " + std::to_string(t) : std::string());
        d->warning[w].lastinfo = -1;  // report each kind once
      }
    }
  }
  clock_.advance_to(after);
  if (config_.trajectory_period > 0 && after >= next_sample_) {
    sample_trajectory();
    next_sample_ += from_seconds(config_.trajectory_period);
  }
  if (on_tick_) on_tick_(*this);
  wall_ += std::chrono::steady_clock::now() - wall0;
  if (gate_ != nullptr) gate_->release_tick(after);
}

void World::tick_tiled() {
  const SimNanos now = clock_.now();
  const double dt = config_.control_period;
  const int ntiles = tiles_->tiles();
  if (groups_.empty()) regroup();
  // Each tile's robots and model are its own: the tiles run on the pool's threads.
  pool_->run(ntiles, [&](int t) {
    for (int r : groups_[static_cast<size_t>(t)])
      bodies_[static_cast<size_t>(r)]->pre_step(tiles_->data(t), now, dt);
  });
  const SimNanos step_ns = tick_ / substeps_;
  for (int s = 0; s < substeps_; ++s) {
    tiles_->sync_ghosts();  // where the other tiles' robots are now
    pool_->run(ntiles, [&](int t) {
      mjData* d = tiles_->data(t);
      for (int r : groups_[static_cast<size_t>(t)])
        bodies_[static_cast<size_t>(r)]->apply_motors(d);
      mj_step(tiles_->model(t), d);
    });
    ++steps_;
    tiles_->scan(*contacts_, now + (s + 1) * step_ns);
  }
  const SimNanos after = now + tick_;
  ++ticks_;
  const bool rangers_due = ticks_ % static_cast<std::uint64_t>(config_.ranger_every) == 0;
  // Handovers first (on positions), then the kinematics of every tile for the sensors.
  const std::vector<int> moved = tiles_->rebalance();
  for (int r : moved) {
    bodies_[static_cast<size_t>(r)]->rebind(tiles_->model(tiles_->owner(r)), tiles_->ids(r),
                                            tiles_->slot(r));
  }
  if (!moved.empty()) regroup();
  tiles_->sync_ghosts();
  pool_->run(ntiles, [&](int t) {
    mjData* d = tiles_->data(t);
    mj_kinematics(tiles_->model(t), d);
    RayCaster& rays = tiles_->rays(t);
    if (rangers_due) rays.update(d);
    for (int r : groups_[static_cast<size_t>(t)]) {
      bodies_[static_cast<size_t>(r)]->post_step(d, rays, rangers_due, after);
    }
  });
}

void World::regroup() {
  groups_.assign(static_cast<size_t>(tiles_->tiles()), {});
  for (int r = 0; r < num_robots(); ++r)
    groups_[static_cast<size_t>(tiles_->owner(r))].push_back(r);
}

void World::run_for(double seconds) {
  const SimNanos end = clock_.now() + from_seconds(seconds);
  while (clock_.now() < end && !stop_.load()) {
    if (gate_ != nullptr && gate_->is_shut_down()) break;
    tick();
  }
}

bool World::run_until(const std::function<bool()>& done, double max_seconds) {
  const SimNanos end = clock_.now() + from_seconds(max_seconds);
  while (!done() && clock_.now() < end && !stop_.load()) {
    if (gate_ != nullptr && gate_->is_shut_down()) break;
    tick();
  }
  return done();
}

void World::request_stop() {
  stop_.store(true);
}

WorldStats World::stats() const {
  WorldStats s;
  s.ticks = ticks_;
  s.steps = steps_;
  s.sim_s = clock_.now_s();
  s.wall_s = std::chrono::duration<double>(wall_).count();
  if (tiles_) {
    for (int t = 0; t < tiles_->tiles(); ++t) {
      s.ray_casts += tiles_->rays(t).casts();
      s.ray_geom_tests += tiles_->rays(t).geom_tests();
    }
    s.mujoco_warnings = tiles_->warnings();
    return s;
  }
  s.ray_casts = rays_->casts();
  s.ray_geom_tests = rays_->geom_tests();
  for (int w = 0; w < mjNWARNING; ++w) s.mujoco_warnings += data_->warning[w].number;
  return s;
}

}  // namespace garcia
