#include "alloc/registry.h"

#include <stdexcept>

#include "alloc/registry_entry.h"

namespace garcia::alloc {

std::string kind_of(const AllocatorInfo& info) {
  if (info.routes) return "routes, centralized";
  if (!info.distributed) return "centralized";
  return info.wire == WireFormat::kBid ? "distributed, BID rounds" : "distributed, XPREF rounds";
}

std::vector<AllocatorInfo> registered_allocators() {
  std::vector<AllocatorInfo> out;
  for (const auto& e : builtin_entries()) out.push_back(e->info);
  return out;
}

AllocatorRegistry::AllocatorRegistry() : entries_(builtin_entries()) {}
AllocatorRegistry::~AllocatorRegistry() = default;

std::string AllocatorRegistry::load_plugin(const std::string& path) {
  auto lib = std::make_shared<PluginLibrary>(path);
  const std::string name = lib->name();
  if (find(name) != nullptr)
    throw std::runtime_error("allocator plugin '" + path + "' is named '" + name +
                             "', which is already registered; rename it");
  const PluginDescription& d = lib->description();
  auto e = std::make_unique<Entry>();
  e->info = {name, d.description, d.round, d.wire, path, false};
  e->plugin = lib;
  e->make = [lib](const Params& p) { return lib->make_solver(p); };
  if (d.round) e->make_distributed = [lib](const Params& p) { return lib->make_round(p); };
  entries_.push_back(std::move(e));
  return name;
}

void AllocatorRegistry::add(const std::string& name, const std::string& description, Factory make) {
  if (name.empty() || !make) throw std::invalid_argument("allocator: a name and a factory");
  if (find(name) != nullptr) {
    throw std::invalid_argument("allocator '" + name + "' is already registered; rename it");
  }
  auto e = std::make_unique<Entry>();
  e->info = {name, description, false, WireFormat::kXPref, "in-process", false};
  e->make = std::move(make);
  entries_.push_back(std::move(e));
}

bool AllocatorRegistry::unload_plugin(const std::string& name) {
  for (auto it = entries_.begin(); it != entries_.end(); ++it) {
    if ((*it)->info.name == name && (*it)->plugin) {
      entries_.erase(it);
      return true;
    }
  }
  return false;
}

std::vector<AllocatorInfo> AllocatorRegistry::list() const {
  std::vector<AllocatorInfo> out;
  for (const auto& e : entries_) out.push_back(e->info);
  return out;
}

const AllocatorInfo* AllocatorRegistry::find(const std::string& name) const {
  for (const auto& e : entries_)
    if (e->info.name == name) return &e->info;
  return nullptr;
}

namespace {

std::string known_names(const std::vector<std::unique_ptr<AllocatorRegistry::Entry>>& es) {
  std::string s;
  for (const auto& e : es) s += (s.empty() ? "" : ", ") + e->info.name;
  return s;
}

}  // namespace

std::unique_ptr<Allocator> AllocatorRegistry::make(const std::string& name,
                                                   const Params& params) const {
  for (const auto& e : entries_) {
    if (e->info.name != name) continue;
    if (!e->make)
      throw std::invalid_argument(
          "allocator '" + name +
          "' plans routes (an ordered list of tasks per robot) and needs a mission, where "
          "robots decide again as tasks are served; a one-shot decision gives each robot one "
          "target: choose a one-target allocator (arena list allocators)");
    return e->make(params);
  }
  throw std::invalid_argument("unknown allocator '" + name + "' (known: " + known_names(entries_) +
                              ")");
}

std::unique_ptr<RouteAllocator> AllocatorRegistry::make_routes(const std::string& name,
                                                               const Params& params) const {
  for (const auto& e : entries_) {
    if (e->info.name != name) continue;
    if (e->make_routes) return e->make_routes(params);
    return std::make_unique<AssignmentRouteAllocator>(e->make(params));
  }
  throw std::invalid_argument("unknown allocator '" + name + "' (known: " + known_names(entries_) +
                              ")");
}

std::unique_ptr<DistributedAllocator> AllocatorRegistry::make_distributed(
    const std::string& name, const Params& params) const {
  for (const auto& e : entries_) {
    if (e->info.name != name) continue;
    if (!e->make_distributed)
      throw std::invalid_argument("allocator '" + name +
                                  "' is centralized: every robot runs it on the full matrix");
    return e->make_distributed(params);
  }
  throw std::invalid_argument("unknown allocator '" + name + "' (known: " + known_names(entries_) +
                              ")");
}

}  // namespace garcia::alloc
