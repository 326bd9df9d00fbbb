#include "physics/tile_set.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics/placements.h"

namespace garcia {

struct TileSet::Tile {
  Scene scene;                      // the tile's model, slot ids (scene.robots) and ghost ids
  MjDataPtr data;                   // its state
  std::unique_ptr<RayCaster> rays;  // its rays (slot i = RayCaster robot i)
  std::vector<int> slot_robot;      // slot -> robot, -1 parked
  std::vector<int> ghost_robot;     // ghost -> robot, -1 parked
  std::vector<int> robot_ghost;     // robot -> ghost here, -1 none
  std::vector<int> geom_robot;      // geom -> robot (slots and ghosts), -1 none
  std::vector<char> owned;          // robot -> simulated here
  int ghosts = 0;                   // ghosts shown now
};

namespace {

constexpr double kParkOff = 8.0;     // m off the map's west/east edge where spare slots wait
constexpr double kParkPitch = 0.7;   // m between two parked bodies
constexpr int kParkRow = 64;         // parked bodies per row
constexpr double kParkHeight = 2.0;  // m above the surface

void set_quat_yaw(mjtNum* q, double yaw) {
  q[0] = std::cos(yaw / 2);
  q[1] = 0;
  q[2] = 0;
  q[3] = std::sin(yaw / 2);
}

// A robot's whole state from slot `from` of one tile's data to slot `to` of another's (or of
// the same tile recompiled): positions, velocities, the solver's warm start, wheel torques.
void copy_robot_state(const mjData* a, const RobotIds& from, mjData* b, const RobotIds& to) {
  for (int i = 0; i < 7; ++i) b->qpos[to.qpos_adr + i] = a->qpos[from.qpos_adr + i];
  for (int i = 0; i < 6; ++i) {
    b->qvel[to.dof_adr + i] = a->qvel[from.dof_adr + i];
    b->qacc_warmstart[to.dof_adr + i] = a->qacc_warmstart[from.dof_adr + i];
  }
  for (int w = 0; w < 2; ++w) {
    b->qpos[to.wheel_qpos[w]] = a->qpos[from.wheel_qpos[w]];
    b->qvel[to.wheel_dof[w]] = a->qvel[from.wheel_dof[w]];
    b->qacc_warmstart[to.wheel_dof[w]] = a->qacc_warmstart[from.wheel_dof[w]];
    b->qfrc_applied[to.wheel_dof[w]] = a->qfrc_applied[from.wheel_dof[w]];
  }
}

}  // namespace

TileSet::TileSet(const SceneSpec& spec, const TileLayout& layout, const TileConfig& config,
                 RayMode rays)
    : layout_(layout), config_(config), spec_(spec), ray_mode_(rays) {
  if (!(config.halo >= 0) || config.halo > 20) {
    throw std::invalid_argument("tile halo must be 0 to 20 m");
  }
  if (config.spare < 1 || config.spare > 1000) {
    throw std::invalid_argument("spare slots per tile must be 1 to 1000");
  }
  const std::vector<RobotPlacement> placements = resolve_placements(spec);
  const int n = static_cast<int>(placements.size());
  for (const RobotPlacement& p : placements) {
    names_.push_back(p.name);
    starts_.push_back(*p.pose);
  }
  const std::string models_dir = spec.models_dir.empty() ? default_models_dir() : spec.models_dir;
  spec_.models_dir = models_dir;
  grid_ = arena_grid(spec.arena, models_dir);
  const int k = layout_.count();
  std::vector<int> own(static_cast<size_t>(k), 0), ghost(static_cast<size_t>(k), 0);
  owner_.resize(static_cast<size_t>(n));
  for (int r = 0; r < n; ++r) {
    const Pose2& p = starts_[static_cast<size_t>(r)];
    owner_[static_cast<size_t>(r)] = layout_.tile_of(p.x, p.y);
    ++own[static_cast<size_t>(owner_[static_cast<size_t>(r)])];
    for (int t = 0; t < k; ++t) {
      if (t != owner_[static_cast<size_t>(r)] && layout_.distance(t, p.x, p.y) < config.halo) {
        ++ghost[static_cast<size_t>(t)];
      }
    }
  }
  slot_.assign(static_cast<size_t>(n), -1);
  for (int t = 0; t < k; ++t) {
    // Ghosts have no dofs and cost next to nothing parked: half as many again are kept.
    const int g = ghost[static_cast<size_t>(t)];
    tiles_.push_back(
        make_tile(own[static_cast<size_t>(t)] + config.spare, g + g / 2 + config.spare));
    const Tile& tile = *tiles_.back();
    for (int s = 0; s < static_cast<int>(tile.slot_robot.size()); ++s) park_slot(t, s);
    for (int j = 0; j < static_cast<int>(tile.ghost_robot.size()); ++j) free_ghost(t, j);
  }
  for (int r = 0; r < n; ++r) {
    const int t = owner_[static_cast<size_t>(r)];
    const int s = take_slot(t);
    Tile& tile = *tiles_[static_cast<size_t>(t)];
    const RobotIds& id = tile.scene.robots[static_cast<size_t>(s)];
    mjtNum* q = tile.data->qpos + id.qpos_adr;
    const Pose2& p = starts_[static_cast<size_t>(r)];
    q[0] = p.x;
    q[1] = p.y;
    q[2] = tile.scene.model->qpos0[id.qpos_adr + 2];
    set_quat_yaw(q + 3, p.yaw);
    assign_slot(t, s, r);
  }
  for (int r = 0; r < n; ++r) {
    const Pose2& p = starts_[static_cast<size_t>(r)];
    for (int t = 0; t < k; ++t) {
      if (t != owner_[static_cast<size_t>(r)] && layout_.distance(t, p.x, p.y) < config.halo) {
        assign_ghost(t, take_ghost(t), r);
      }
    }
  }
  sync_ghosts();
  for (auto& tile : tiles_) {
    mj_forward(tile->scene.model.get(), tile->data.get());
    tile->rays = std::make_unique<RayCaster>(tile->scene.model.get(), tile->data.get(),
                                             tile->scene.robots, rays);
    tile->rays->update(tile->data.get());
  }
}

std::unique_ptr<TileSet::Tile> TileSet::make_tile(int slots, int ghosts) const {
  const int n = robots();
  SceneSpec tile_spec = spec_;
  // Slots are composed on distinct cells of the map, then parked or re-posed.
  const int cells = grid_.rows * grid_.cols;
  if (slots > cells) {
    throw std::runtime_error("a tile of " + layout_.describe() + " needs " + std::to_string(slots) +
                             " robot slots but the map has " + std::to_string(cells) +
                             " cells; use a larger arena");
  }
  tile_spec.robots = spread_placements(grid_, slots);
  for (int s = 0; s < slots; ++s) {
    tile_spec.robots[static_cast<size_t>(s)].name = "s" + std::to_string(s);
  }
  tile_spec.ghosts = ghosts;
  auto tile = std::make_unique<Tile>();
  tile->scene = build_scene(tile_spec);
  const mjModel* m = tile->scene.model.get();
  tile->data.reset(mj_makeData(m));
  if (!tile->data) {
    throw std::runtime_error("MuJoCo could not allocate a tile's data (" + std::to_string(slots) +
                             " robot slots, " + std::to_string(m->njmax) +
                             " constraint rows); use more tiles or fewer robots");
  }
  tile->slot_robot.assign(static_cast<size_t>(slots), -1);
  tile->ghost_robot.assign(static_cast<size_t>(ghosts), -1);
  tile->robot_ghost.assign(static_cast<size_t>(n), -1);
  tile->geom_robot.assign(static_cast<size_t>(m->ngeom), -1);
  tile->owned.assign(static_cast<size_t>(n), 0);
  return tile;
}

void TileSet::grow(int t, int slots, int ghosts) {
  std::unique_ptr<Tile> old = std::move(tiles_[static_cast<size_t>(t)]);
  tiles_[static_cast<size_t>(t)] = make_tile(slots, ghosts);
  Tile& tile = *tiles_[static_cast<size_t>(t)];
  const mjData* a = old->data.get();
  mjData* b = tile.data.get();
  b->time = a->time;
  for (int s = 0; s < static_cast<int>(tile.slot_robot.size()); ++s) park_slot(t, s);
  for (int j = 0; j < static_cast<int>(tile.ghost_robot.size()); ++j) free_ghost(t, j);
  for (size_t s = 0; s < old->slot_robot.size(); ++s) {
    const int r = old->slot_robot[s];
    if (r < 0) continue;
    copy_robot_state(a, old->scene.robots[s], b, tile.scene.robots[s]);
    assign_slot(t, static_cast<int>(s), r);
    regrow_.push_back(r);
  }
  for (size_t j = 0; j < old->ghost_robot.size(); ++j) {
    if (old->ghost_robot[j] >= 0) assign_ghost(t, static_cast<int>(j), old->ghost_robot[j]);
  }
  sync_ghosts();
  for (int w = 0; w < mjNWARNING; ++w) retired_warnings_ += a->warning[w].number;
  retired_con_ = std::max(retired_con_, a->maxuse_con);
  retired_efc_ = std::max(retired_efc_, a->maxuse_efc);
  tile.rays = std::make_unique<RayCaster>(tile.scene.model.get(), b, tile.scene.robots, ray_mode_);
  tile.rays->update(b);
  ++regrown_;
}

TileSet::~TileSet() = default;

const mjModel* TileSet::model(int t) const {
  return tiles_.at(static_cast<size_t>(t))->scene.model.get();
}
mjData* TileSet::data(int t) const {
  return tiles_.at(static_cast<size_t>(t))->data.get();
}
RayCaster& TileSet::rays(int t) {
  return *tiles_.at(static_cast<size_t>(t))->rays;
}

RobotIds TileSet::ids(int robot) const {
  const Tile& tile = *tiles_[static_cast<size_t>(owner(robot))];
  RobotIds id = tile.scene.robots[static_cast<size_t>(slot(robot))];
  id.name = names_[static_cast<size_t>(robot)];
  id.start = starts_[static_cast<size_t>(robot)];
  return id;
}

void TileSet::park_slot(int t, int s) const {
  Tile& tile = *tiles_[static_cast<size_t>(t)];
  const RobotIds& id = tile.scene.robots[static_cast<size_t>(s)];
  mjData* d = tile.data.get();
  mjtNum* q = d->qpos + id.qpos_adr;
  q[0] = grid_.origin_x + grid_.width() + kParkOff + (s % kParkRow) * kParkPitch;
  q[1] = grid_.origin_y - (s / kParkRow) * kParkPitch;
  q[2] = grid_.surface_z + kParkHeight;
  set_quat_yaw(q + 3, 0);
  for (int i = 0; i < 6; ++i) d->qvel[id.dof_adr + i] = 0;
  for (int w = 0; w < 2; ++w) {
    d->qvel[id.wheel_dof[w]] = 0;
    d->qfrc_applied[id.wheel_dof[w]] = 0;
  }
}

void TileSet::assign_slot(int t, int s, int robot) {
  Tile& tile = *tiles_[static_cast<size_t>(t)];
  tile.slot_robot[static_cast<size_t>(s)] = robot;
  const RobotIds& id = tile.scene.robots[static_cast<size_t>(s)];
  for (int g = id.geom_begin; g < id.geom_end; ++g) tile.geom_robot[static_cast<size_t>(g)] = robot;
  tile.owned[static_cast<size_t>(robot)] = 1;
  owner_[static_cast<size_t>(robot)] = t;
  slot_[static_cast<size_t>(robot)] = s;
}

void TileSet::free_slot(int t, int s) {
  Tile& tile = *tiles_[static_cast<size_t>(t)];
  const int r = tile.slot_robot[static_cast<size_t>(s)];
  if (r >= 0) tile.owned[static_cast<size_t>(r)] = 0;
  tile.slot_robot[static_cast<size_t>(s)] = -1;
  const RobotIds& id = tile.scene.robots[static_cast<size_t>(s)];
  for (int g = id.geom_begin; g < id.geom_end; ++g) tile.geom_robot[static_cast<size_t>(g)] = -1;
  park_slot(t, s);
}

void TileSet::assign_ghost(int t, int j, int robot) {
  Tile& tile = *tiles_[static_cast<size_t>(t)];
  tile.ghost_robot[static_cast<size_t>(j)] = robot;
  tile.robot_ghost[static_cast<size_t>(robot)] = j;
  const GhostIds& g = tile.scene.ghosts[static_cast<size_t>(j)];
  for (int i = g.geom_begin; i < g.geom_end; ++i) tile.geom_robot[static_cast<size_t>(i)] = robot;
  most_ghosts_ = std::max(most_ghosts_, ++tile.ghosts);
}

void TileSet::free_ghost(int t, int j) {
  Tile& tile = *tiles_[static_cast<size_t>(t)];
  const int r = tile.ghost_robot[static_cast<size_t>(j)];
  if (r >= 0) {
    tile.robot_ghost[static_cast<size_t>(r)] = -1;
    --tile.ghosts;
  }
  tile.ghost_robot[static_cast<size_t>(j)] = -1;
  const GhostIds& g = tile.scene.ghosts[static_cast<size_t>(j)];
  for (int i = g.geom_begin; i < g.geom_end; ++i) tile.geom_robot[static_cast<size_t>(i)] = -1;
  mjtNum* pos = tile.data->mocap_pos + 3 * g.mocap;
  pos[0] = grid_.origin_x - kParkOff - (j % kParkRow) * kParkPitch;
  pos[1] = grid_.origin_y - (j / kParkRow) * kParkPitch;
  pos[2] = grid_.surface_z + kParkHeight;
  set_quat_yaw(tile.data->mocap_quat + 4 * g.mocap, 0);
}

int TileSet::take_slot(int t) {
  for (;;) {
    const Tile& tile = *tiles_[static_cast<size_t>(t)];
    for (size_t s = 0; s < tile.slot_robot.size(); ++s) {
      if (tile.slot_robot[s] < 0) return static_cast<int>(s);
    }
    const int slots = static_cast<int>(tile.slot_robot.size());
    grow(t, slots + std::max(config_.spare, slots / 8), static_cast<int>(tile.ghost_robot.size()));
  }
}

int TileSet::take_ghost(int t) {
  for (;;) {
    const Tile& tile = *tiles_[static_cast<size_t>(t)];
    for (size_t j = 0; j < tile.ghost_robot.size(); ++j) {
      if (tile.ghost_robot[j] < 0) return static_cast<int>(j);
    }
    const int ghosts = static_cast<int>(tile.ghost_robot.size());
    grow(t, static_cast<int>(tile.slot_robot.size()), ghosts + std::max(config_.spare, ghosts / 2));
  }
}

void TileSet::sync_ghosts() {
  for (auto& tile : tiles_) {
    if (tile->ghosts == 0) continue;
    for (size_t j = 0; j < tile->ghost_robot.size(); ++j) {
      const int r = tile->ghost_robot[j];
      if (r < 0) continue;
      const Tile& own = *tiles_[static_cast<size_t>(owner(r))];
      const mjtNum* q = own.data->qpos + own.scene.robots[static_cast<size_t>(slot(r))].qpos_adr;
      const int mocap = tile->scene.ghosts[j].mocap;
      for (int i = 0; i < 3; ++i) tile->data->mocap_pos[3 * mocap + i] = q[i];
      for (int i = 0; i < 4; ++i) tile->data->mocap_quat[4 * mocap + i] = q[3 + i];
    }
  }
}

void TileSet::scan(ContactMonitor& contacts, SimNanos now) const {
  for (const auto& tile : tiles_) {
    contacts.scan_tile(tile->scene.model.get(), tile->data.get(), now, tile->geom_robot,
                       tile->owned);
  }
  for (int r = 0; r < robots(); ++r) contacts.observe_height(r, z(r), now);
}

std::vector<int> TileSet::rebalance() {
  std::vector<int> moved;
  regrow_.clear();
  const int k = tiles();
  for (int r = 0; r < robots(); ++r) {
    const int from = owner(r);
    Tile& src = *tiles_[static_cast<size_t>(from)];
    const RobotIds& sid = src.scene.robots[static_cast<size_t>(slot(r))];
    const mjtNum x = src.data->qpos[sid.qpos_adr], y = src.data->qpos[sid.qpos_adr + 1];
    if (layout_.distance(from, x, y) > kHandoverMargin) {
      const int to = layout_.tile_of(x, y);
      const int s = take_slot(to);
      Tile& dst = *tiles_[static_cast<size_t>(to)];
      const RobotIds& did = dst.scene.robots[static_cast<size_t>(s)];
      copy_robot_state(src.data.get(), sid, dst.data.get(), did);
      free_slot(from, slot(r));
      if (dst.robot_ghost[static_cast<size_t>(r)] >= 0) {
        free_ghost(to, dst.robot_ghost[static_cast<size_t>(r)]);
      }
      assign_slot(to, s, r);
      ++handovers_;
      moved.push_back(r);
    }
    for (int t = 0; t < k; ++t) {
      if (t == owner(r)) continue;
      const bool want = layout_.distance(t, x, y) < config_.halo;
      const int have = tiles_[static_cast<size_t>(t)]->robot_ghost[static_cast<size_t>(r)];
      if (want && have < 0) {
        const int j = take_ghost(t);
        assign_ghost(t, j, r);
      } else if (!want && have >= 0) {
        free_ghost(t, have);
      }
    }
  }
  for (int t = 0; t < k; ++t) {
    Tile& tile = *tiles_[static_cast<size_t>(t)];
    for (size_t s = 0; s < tile.slot_robot.size(); ++s) {
      if (tile.slot_robot[s] < 0) park_slot(t, static_cast<int>(s));
    }
  }
  moved.insert(moved.end(), regrow_.begin(), regrow_.end());
  std::sort(moved.begin(), moved.end());
  moved.erase(std::unique(moved.begin(), moved.end()), moved.end());
  return moved;
}

Pose2 TileSet::pose(int robot) const {
  const Tile& tile = *tiles_[static_cast<size_t>(owner(robot))];
  const int b = tile.scene.robots[static_cast<size_t>(slot(robot))].body;
  const mjData* d = tile.data.get();
  const mjtNum* q = d->xquat + 4 * b;
  return Pose2{d->xpos[3 * b], d->xpos[3 * b + 1],
               std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]))};
}

double TileSet::z(int robot) const {
  const Tile& tile = *tiles_[static_cast<size_t>(owner(robot))];
  return tile.data->xpos[3 * tile.scene.robots[static_cast<size_t>(slot(robot))].body + 2];
}

TileStats TileSet::stats() const {
  TileStats s;
  s.tiles = tiles();
  s.maxuse_con = retired_con_;
  s.maxuse_efc = retired_efc_;
  s.regrown = regrown_;
  for (const auto& tile : tiles_) {
    s.slots += static_cast<int>(tile->slot_robot.size());
    s.ghost_slots += static_cast<int>(tile->ghost_robot.size());
    s.njmax = std::max(s.njmax, tile->scene.model->njmax);
    s.nconmax = std::max(s.nconmax, tile->scene.model->nconmax);
    s.nv += tile->scene.model->nv;
    s.maxuse_con = std::max(s.maxuse_con, tile->data->maxuse_con);
    s.maxuse_efc = std::max(s.maxuse_efc, tile->data->maxuse_efc);
    s.data_mb += (static_cast<double>(tile->data->nbuffer) +
                  static_cast<double>(tile->data->nstack) * sizeof(mjtNum)) /
                 (1024.0 * 1024.0);
  }
  s.handovers = handovers_;
  s.most_ghosts = most_ghosts_;
  return s;
}

int TileSet::warnings() const {
  int n = retired_warnings_;
  for (const auto& tile : tiles_) {
    for (int w = 0; w < mjNWARNING; ++w) n += tile->data->warning[w].number;
  }
  return n;
}

}  // namespace garcia
