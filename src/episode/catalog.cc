#include "episode/catalog.h"

#include <algorithm>
#include <filesystem>

#include "agents/strategy_registry.h"
#include "alloc/registry.h"
#include "plan/planner.h"
#include "physics/generated_arena.h"
#include "physics/scene_builder.h"

namespace garcia::episode {

namespace {

std::vector<std::filesystem::path> arena_files(const std::string& models_dir) {
  const std::filesystem::path dir = std::filesystem::path(models_dir) / "arenas";
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(dir)) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.is_regular_file() && entry.path().extension() == ".xml")
        files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

Catalog builtin_catalog(const std::string& models_dir) {
  Catalog c;
  for (const alloc::AllocatorInfo& a : alloc::registered_allocators())
    c.allocators.push_back(a.name);
  // Decision algorithms of their own (agents/strategy_registry.h) are named as allocators too.
  for (const std::string& name : agents::StrategyRegistry::global().algorithm_names())
    c.allocators.push_back(name);
  c.planners = plan::planner_names();
  c.models_dir = models_dir;
  for (const auto& f : arena_files(models_dir))
    c.arenas.push_back({f.stem().string(), read_arena_grid(f.string())});
  return c;
}

std::vector<std::string> arena_names(const std::string& models_dir) {
  std::vector<std::string> names;
  for (const auto& f : arena_files(models_dir)) names.push_back(f.stem().string());
  return names;
}

std::optional<ArenaInfo> Catalog::find_arena(const std::string& name) const {
  for (const ArenaInfo& a : arenas) {
    if (a.name == name) return a;
  }
  if (const auto size = generated_arena_size(name))
    return ArenaInfo{name, generated_arena_grid(*size)};
  return std::nullopt;
}

}  // namespace garcia::episode
