#include "agents/strategy_registry.h"

#include <stdexcept>

#include "agents/strategy_cbba.h"
#include "agents/strategy_centralized.h"
#include "agents/strategy_rounds.h"
#include "agents/strategy_routes.h"
#include "agents/strategy_thesis_pref.h"

namespace garcia::agents {

namespace {

template <class S>
StrategyFactory factory() {
  return [](const AgentConfig& c, const alloc::AllocatorRegistry& r) {
    return std::make_unique<S>(c, r);
  };
}

// The built-in families, in the order they are asked. A new strategy is one more line here.
std::vector<StrategyEntry> builtin_strategies() {
  using Info = alloc::AllocatorInfo;
  return {
      {"cbba", "the consensus-based bundle algorithm over the radio (one target per robot)",
       false,
       [](const AgentConfig& c, const Info&) { return c.allocator == "cbba" && !c.routes(); },
       factory<CbbaStrategy>()},
      {"thesis-pref", "Appendix C's PREF iterations (a distributed allocator on the thesis wire)",
       false,
       [](const AgentConfig&, const Info& i) {
         return i.distributed && i.wire == alloc::WireFormat::kThesisPref;
       },
       factory<ThesisPrefStrategy>()},
      {"rounds", "synchronous XPREF / BID rounds of a distributed allocator", false,
       [](const AgentConfig&, const Info& i) { return i.distributed; }, factory<RoundsStrategy>()},
      {"routes", "a route per robot from a centralized allocator (missions that replan)", false,
       [](const AgentConfig& c, const Info&) { return c.routes(); }, factory<RoutesStrategy>()},
      {"centralized", "one centralized solve on the canonical matrix (every robot alike)", false,
       [](const AgentConfig&, const Info&) { return true; }, factory<CentralizedStrategy>()},
  };
}

}  // namespace

StrategyRegistry::StrategyRegistry() : entries_(builtin_strategies()) {}

StrategyRegistry& StrategyRegistry::global() {
  static StrategyRegistry registry;
  return registry;
}

void StrategyRegistry::add(StrategyEntry entry) {
  if (entry.name.empty() || !entry.make || (!entry.algorithm && !entry.claims)) {
    throw std::invalid_argument("strategy registry: an entry needs a name, make and (for a "
                                "family) claims");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (const StrategyEntry& e : entries_) {
    if (e.name == entry.name) {
      throw std::invalid_argument("strategy registry: '" + entry.name + "' is taken");
    }
  }
  // Algorithms before families (they are named, families are fallbacks); the newest first.
  entries_.insert(entry.algorithm ? entries_.begin() : entries_.end(), std::move(entry));
}

std::unique_ptr<DecisionStrategy> StrategyRegistry::make(
    const AgentConfig& config, const alloc::AllocatorRegistry& registry) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const StrategyEntry& e : entries_) {
    if (e.algorithm && e.name == config.allocator) return e.make(config, registry);
  }
  if (const alloc::AllocatorInfo* info = registry.find(config.allocator)) {
    for (const StrategyEntry& e : entries_) {
      if (!e.algorithm && e.claims(config, *info)) return e.make(config, registry);
    }
  }
  std::string known;
  for (const auto& a : registry.list()) known += (known.empty() ? "" : ", ") + a.name;
  for (const StrategyEntry& e : entries_) {
    if (e.algorithm) known += ", " + e.name;
  }
  throw std::invalid_argument("agent: unknown allocator '" + config.allocator +
                              "'; choose one of: " + known);
}

std::vector<std::string> StrategyRegistry::algorithm_names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const StrategyEntry& e : entries_) {
    if (e.algorithm) out.push_back(e.name);
  }
  return out;
}

std::vector<StrategyEntry> StrategyRegistry::entries() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_;
}

}  // namespace garcia::agents
