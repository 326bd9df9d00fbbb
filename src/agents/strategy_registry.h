// Which decision strategy a robot runs (agents/decision_strategy.h). An entry either claims the
// allocators of one family (the built-ins: by the allocator's kind and the mission policy) or
// is an algorithm of its own, named by AgentConfig::allocator ("cbba"). A new distributed
// algorithm is a new strategy: its own files and one entry, in builtin list of
// strategy_registry.cc or added at run time by a program or test (StrategyRegistry::add).
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "agents/decision_strategy.h"

namespace garcia::agents {

// Builds the strategy of one robot; throws std::invalid_argument on bad parameters.
using StrategyFactory = std::function<std::unique_ptr<DecisionStrategy>(
    const AgentConfig& config, const alloc::AllocatorRegistry& registry)>;

struct StrategyEntry {
  std::string name;         // a family ("centralized") or an algorithm's own name ("cbba")
  std::string description;  // one line, for listings
  bool algorithm = false;   // true: AgentConfig::allocator names it (no allocator behind it)
  // A family's rule: does it decide for this robot? `info` is the allocator's registry entry.
  std::function<bool(const AgentConfig&, const alloc::AllocatorInfo&)> claims;
  StrategyFactory make;  // builds it
};

class StrategyRegistry {
 public:
  StrategyRegistry();                 // the built-in entries
  static StrategyRegistry& global();  // the one every robot of the process uses
  // Adds an entry; algorithms added later are looked up first. Throws std::invalid_argument
  // for a name already taken or an entry without `make` (or a family without `claims`).
  void add(StrategyEntry entry);
  // The strategy for this robot: the algorithm named by config.allocator, else the first
  // family that claims its allocator. Throws std::invalid_argument naming the choices when
  // the allocator is neither registered nor an algorithm.
  std::unique_ptr<DecisionStrategy> make(const AgentConfig& config,
                                         const alloc::AllocatorRegistry& registry) const;
  std::vector<std::string> algorithm_names() const;  // names AgentConfig::allocator may use
  std::vector<StrategyEntry> entries() const;        // every entry, in lookup order

 private:
  mutable std::mutex mutex_;            // add() may run beside make() on robot threads
  std::vector<StrategyEntry> entries_;  // families in order; algorithms first, newest first
};

}  // namespace garcia::agents
