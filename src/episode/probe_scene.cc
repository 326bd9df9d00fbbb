#include "episode/probe_scene.h"

#include <map>
#include <mutex>
#include <utility>

namespace garcia::episode {

std::shared_ptr<const Scene> probe_scene(const std::string& arena, const std::string& models_dir) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, std::string>, std::shared_ptr<const Scene>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  // "" is the default directory: one entry for it, however the caller names it.
  auto& slot = cache[{models_dir.empty() ? default_models_dir() : models_dir, arena}];
  if (slot) return slot;
  SceneSpec spec;
  spec.arena = arena;
  spec.models_dir = models_dir;
  RobotPlacement probe;
  probe.name = "probe";
  probe.cell = {0, 0};
  spec.robots.push_back(probe);
  slot = std::make_shared<const Scene>(build_scene(spec));
  return slot;
}

}  // namespace garcia::episode
