#include "episode/arena_occupancy.h"

#include <chrono>
#include <map>
#include <mutex>
#include <utility>

#include "core/log.h"
#include "episode/probe_scene.h"
#include "physics/occupancy_grid.h"
#include "physics/scene_builder.h"

namespace garcia::episode {

std::shared_ptr<const maps::OccupancyMap> arena_occupancy(const std::string& arena,
                                                            const std::string& models_dir) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, std::string>, std::shared_ptr<const maps::OccupancyMap>>
      cache;
  std::lock_guard<std::mutex> lock(mutex);
  // "" is the default directory: one entry for it, however the caller names it.
  auto& slot = cache[{models_dir.empty() ? default_models_dir() : models_dir, arena}];
  if (slot) return slot;
  const auto start = std::chrono::steady_clock::now();
  auto map = std::make_shared<const maps::OccupancyMap>(
      build_occupancy(*probe_scene(arena, models_dir)));
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  GARCIA_LOG(kDebug, "episode") << "occupancy map of arena " << arena << ": "
                                << map->blocked_count() << " of " << map->rows * map->cols
                                << " cells blocked, built in " << ms << " ms";
  slot = map;
  return slot;
}

}  // namespace garcia::episode
