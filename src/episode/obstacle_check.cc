#include "episode/obstacle_check.h"

#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "episode/probe_scene.h"
#include "physics/obstacle_probe.h"
#include "physics/scene_builder.h"

namespace garcia::episode {

namespace {

// An arena's probe scene (probe_scene.h) and the probe of its one robot.
struct ArenaProbe {
  std::shared_ptr<const Scene> scene;    // the arena plus robot "probe" at cell (0, 0)
  std::unique_ptr<ObstacleProbe> probe;  // probes with that robot
};

std::mutex& cache_mutex() {
  static std::mutex m;
  return m;
}

// The probe of `arena` (compiled on first use); call with cache_mutex() held.
ArenaProbe& arena_probe(const std::string& arena, const std::string& models_dir) {
  static std::map<std::pair<std::string, std::string>, std::unique_ptr<ArenaProbe>> cache;
  auto& slot = cache[{models_dir, arena}];
  if (!slot) {
    auto p = std::make_unique<ArenaProbe>();
    p->scene = probe_scene(arena, models_dir);
    p->probe = std::make_unique<ObstacleProbe>(*p->scene, 0);
    slot = std::move(p);
  }
  return *slot;
}

std::vector<std::string> covered_by(ArenaProbe& a, Cell cell, double yaw) {
  const maps::Point2 c = a.scene->grid.cell_center(cell.row, cell.col);
  std::vector<std::string> out;
  for (const int g : a.probe->overlapping({c.x, c.y, yaw})) out.push_back(a.probe->label(g));
  return out;
}

std::string cell_text(Cell c) {
  return "(" + std::to_string(c.row) + ", " + std::to_string(c.col) + ")";
}

std::string names(const std::vector<std::string>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    out += (i == 0 ? "'" : i + 1 == v.size() ? " and '" : ", '") + v[i] + "'";
  }
  return out;
}

}  // namespace

std::vector<std::string> start_covered_by(const std::string& arena, const std::string& models_dir,
                                          Cell cell, const std::string& facing) {
  double yaw = maps::kYawNorth;
  if (!maps::yaw_of_direction(facing, &yaw)) return {};  // check_scenario reports a bad heading
  std::lock_guard<std::mutex> lock(cache_mutex());
  return covered_by(arena_probe(arena, models_dir), cell, yaw);
}

std::vector<std::string> target_covered_by(const std::string& arena, const std::string& models_dir,
                                           Cell cell) {
  std::lock_guard<std::mutex> lock(cache_mutex());
  ArenaProbe& a = arena_probe(arena, models_dir);
  std::vector<std::string> first;
  for (const double yaw : {maps::kYawNorth, maps::kYawEast, maps::kYawSouth, maps::kYawWest}) {
    std::vector<std::string> here = covered_by(a, cell, yaw);
    if (here.empty()) return {};  // a robot fits facing this way
    if (first.empty()) first = std::move(here);
  }
  return first;
}

void check_obstacles(const Scenario& s, const std::string& models_dir) {
  auto fail = [&](const std::string& field, Cell c, const std::vector<std::string>& by,
                  const std::string& how) {
    throw std::invalid_argument("scenario: " + field + ": cell " + cell_text(c) +
                                " is covered by obstacle" + (by.size() > 1 ? "s " : " ") +
                                names(by) + " of arena " + s.arena + " (" + how + ")");
  };
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSpec& r = s.robots[i];
    const auto by = start_covered_by(s.arena, models_dir, r.cell, r.facing);
    if (!by.empty()) {
      fail("robots[" + std::to_string(i) + "]", r.cell, by,
           "the robot would start inside it facing " + r.facing);
    }
  }
  for (std::size_t j = 0; j < s.targets.size(); ++j) {
    const auto by = target_covered_by(s.arena, models_dir, s.targets[j]);
    if (!by.empty()) {
      fail("targets[" + std::to_string(j) + "]", s.targets[j], by,
           "a robot there would overlap it facing N, E, S and W");
    }
  }
}

}  // namespace garcia::episode
