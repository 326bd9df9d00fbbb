// Internal to garcia_alloc: one registered allocator, and the built-in registration list.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "alloc/plugin_loader.h"
#include "alloc/registry.h"

namespace garcia::alloc {

struct AllocatorRegistry::Entry {
  AllocatorInfo info;                                             // name, description
  std::function<std::unique_ptr<Allocator>(const Params&)> make;  // one-target solver, or {}
  std::function<std::unique_ptr<DistributedAllocator>(const Params&)> make_distributed;  // or {}
  std::function<std::unique_ptr<RouteAllocator>(const Params&)> make_routes;  // route ones only
  std::shared_ptr<PluginLibrary> plugin;  // set for plugins: what the library exports
};

// The built-ins, in order (builtins.cc).
std::vector<std::unique_ptr<AllocatorRegistry::Entry>> builtin_entries();

}  // namespace garcia::alloc
