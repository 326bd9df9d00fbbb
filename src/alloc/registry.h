// The allocator registry: the built-ins (one explicit list, builtins.cc) plus allocators loaded
// from shared libraries at run time (plugin_api.h: centralized, round_plugin_api.h:
// distributed; plugin_loader.h runs their code in worker processes).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "alloc/allocator.h"
#include "alloc/routes.h"

namespace garcia::alloc {

class PluginLibrary;  // an open shared library (plugin_loader.h)

// What the registry knows about one allocator.
struct AllocatorInfo {
  std::string name;                      // e.g. "hungarian"
  std::string description;               // one line
  bool distributed = false;              // true: make_distributed() works too
  WireFormat wire = WireFormat::kXPref;  // for distributed ones: how their vectors travel
  std::string source = "built-in";       // "built-in" or the plugin's path
  bool routes = false;  // true: time-extended, gives routes (make_routes() only, not make())
  bool forbidden_pairs = false;  // true: honours +inf costs exactly (forbidden.h); others refuse
};

// "centralized", "distributed, XPREF rounds", "distributed, BID rounds" or "routes,
// centralized" (a time-extended allocator), for listings.
std::string kind_of(const AllocatorInfo& info);

// The built-ins, in registration order (for `arena list`).
std::vector<AllocatorInfo> registered_allocators();

class AllocatorRegistry {
 public:
  AllocatorRegistry();   // holds the built-ins
  ~AllocatorRegistry();  // allocators made from plugins keep working (own workers)
  AllocatorRegistry(const AllocatorRegistry&) = delete;
  AllocatorRegistry& operator=(const AllocatorRegistry&) = delete;

  // Checks `path` in a worker process and registers the allocator it exports (distributed if
  // it exports the round entry point). Throws std::runtime_error when the file cannot be
  // loaded, lacks an entry point, has another ABI version, crashes while loading or its name
  // clashes. Returns the plugin allocator's name.
  std::string load_plugin(const std::string& path);
  // Registers a centralized allocator made in this process (a test's, a language binding's).
  // `make` builds one instance per robot and round; what it or its solve() throws ends that
  // robot's round with a recorded failure. Throws std::invalid_argument on a name clash or an
  // empty name.
  using Factory = std::function<std::unique_ptr<Allocator>(const Params&)>;
  void add(const std::string& name, const std::string& description, Factory make);
  // Forgets a plugin; allocators already made from it keep their workers until destroyed.
  // Returns false if no plugin has that name.
  bool unload_plugin(const std::string& name);

  std::vector<AllocatorInfo> list() const;                   // built-ins then plugins
  const AllocatorInfo* find(const std::string& name) const;  // nullptr if unknown
  // A centralized solver by name (distributed ones are run through the in-process runner).
  // Throws std::invalid_argument for an unknown name (listing the known ones), bad params or
  // a route allocator (it gives routes, not one target per robot; it needs a mission).
  std::unique_ptr<Allocator> make(const std::string& name, const Params& params = {}) const;
  // A route solver by name: a route allocator itself, or any other allocator through
  // AssignmentRouteAllocator (one task per robot per round). Throws as make() does for an
  // unknown name or bad params.
  std::unique_ptr<RouteAllocator> make_routes(const std::string& name,
                                              const Params& params = {}) const;
  // One robot's instance of a distributed allocator. Throws std::invalid_argument if the name
  // is unknown or the allocator is not distributed.
  std::unique_ptr<DistributedAllocator> make_distributed(const std::string& name,
                                                         const Params& params = {}) const;

  struct Entry;  // one registered allocator (registry.cc)

 private:
  std::vector<std::unique_ptr<Entry>> entries_;  // built-ins first, then plugins
};

}  // namespace garcia::alloc
