// The one registration list of built-in allocators.
#include "alloc/auction.h"
#include "alloc/cbba_allocator.h"
#include "alloc/column_decided.h"
#include "alloc/coupled_selection.h"
#include "alloc/coupled_selection_thesis.h"
#include "alloc/greedy.h"
#include "alloc/greedy_online.h"
#include "alloc/hungarian.h"
#include "alloc/params.h"
#include "alloc/registry_entry.h"
#include "alloc/round_runner.h"
#include "alloc/ssi_auction.h"

namespace garcia::alloc {

namespace {

using EntryPtr = std::unique_ptr<AllocatorRegistry::Entry>;

void no_params(const Params& p, const char* name) {
  ParamReader(p, name).finish();
}

template <typename Make>
EntryPtr centralized(const char* name, const char* description, Make make) {
  auto e = std::make_unique<AllocatorRegistry::Entry>();
  e->info = {name, description, false, WireFormat::kXPref, "built-in", false};
  e->make = [make, name](const Params& p) -> std::unique_ptr<Allocator> {
    no_params(p, name);
    return make();
  };
  return e;
}

template <typename Make>
EntryPtr routes(const char* name, const char* description, Make make) {
  auto e = std::make_unique<AllocatorRegistry::Entry>();
  e->info = {name, description, false, WireFormat::kXPref, "built-in", true};
  e->make_routes = [make, name](const Params& p) -> std::unique_ptr<RouteAllocator> {
    no_params(p, name);
    return make();
  };
  return e;
}

}  // namespace

std::vector<EntryPtr> builtin_entries() {
  std::vector<EntryPtr> list;
  list.push_back(centralized(
      "column-decided",
      "the thesis's Appendix H as listed (two robots can share a target when robots outnumber "
      "targets)",
      [] { return std::make_unique<ColumnDecidedAllocator>(false); }));
  list.push_back(centralized(
      "column-decided-corrected",
      "column-decided run until no column is contested: deferred acceptance, always valid",
      [] { return std::make_unique<ColumnDecidedAllocator>(true); }));
  {
    auto e = std::make_unique<AllocatorRegistry::Entry>();
    e->info = {"coupled-selection",
               "Molnar/Starke selection equations, each robot integrating its row (XPREF rounds)",
               true,
               WireFormat::kXPref,
               "built-in",
               false};
    e->make = [](const Params& p) -> std::unique_ptr<Allocator> {
      const CoupledSelectionConfig c = coupled_selection_config_from(p);
      return std::make_unique<RoundRunnerAllocator>(
          [c] { return std::make_unique<CoupledSelectionRobot>(c); });
    };
    e->make_distributed = [](const Params& p) -> std::unique_ptr<DistributedAllocator> {
      return std::make_unique<CoupledSelectionRobot>(coupled_selection_config_from(p));
    };
    list.push_back(std::move(e));
  }
  {
    auto e = std::make_unique<AllocatorRegistry::Entry>();
    e->info = {"coupled-selection-thesis",
               "Appendix C's coupled selection as listed, plain PREF every iteration (converges "
               "only sometimes)",
               true,
               WireFormat::kThesisPref,
               "built-in",
               false};
    e->make = [](const Params& p) -> std::unique_ptr<Allocator> {
      const ThesisSelectionConfig c = thesis_selection_config_from(p);
      return std::make_unique<RoundRunnerAllocator>(
          [c] { return std::make_unique<ThesisCoupledSelectionRobot>(c); });
    };
    e->make_distributed = [](const Params& p) -> std::unique_ptr<DistributedAllocator> {
      return std::make_unique<ThesisCoupledSelectionRobot>(thesis_selection_config_from(p));
    };
    list.push_back(std::move(e));
  }
  list.push_back(centralized("hungarian",
                             "optimal min-sum assignment (Jonker-Volgenant), rectangular",
                             [] { return std::make_unique<HungarianAllocator>(); }));
  list.back()->info.forbidden_pairs = true;  // inf: a forbidden pair, as scipy's solver
  {
    auto e = std::make_unique<AllocatorRegistry::Entry>();
    e->info = {"auction",
               "Bertsekas' auction with eps-scaling, distributed by BID rounds; within "
               "max(n,m)*epsilon of optimal",
               true,
               WireFormat::kBid,
               "built-in",
               false};
    e->make = [](const Params& p) -> std::unique_ptr<Allocator> {
      return std::make_unique<AuctionAllocator>(auction_config_from(p));
    };
    e->make_distributed = [](const Params& p) -> std::unique_ptr<DistributedAllocator> {
      return std::make_unique<AuctionRobot>(auction_config_from(p));
    };
    list.push_back(std::move(e));
  }
  list.push_back(centralized("greedy", "repeatedly the closest free robot-target pair",
                             [] { return std::make_unique<GreedyAllocator>(); }));
  {
    auto e = std::make_unique<AllocatorRegistry::Entry>();
    e->info = {"cbba",
               "consensus-based bundle algorithm (Choi, Brunet, How 2009), every robot's agent "
               "played on the full graph; bundles of one = CBAA, bundle_length > 1 plans routes",
               false,
               WireFormat::kXPref,
               "built-in",
               false};
    e->make = [](const Params& p) -> std::unique_ptr<Allocator> {
      return std::make_unique<CbbaAllocator>(cbba_config_from(p));
    };
    e->make_routes = [](const Params& p) -> std::unique_ptr<RouteAllocator> {
      return std::make_unique<CbbaRouteAllocator>(cbba_config_from(p));
    };
    list.push_back(std::move(e));
  }
  list.push_back(routes("ssi-auction",
                        "sequential single-item auction: each round the lowest marginal-cost "
                        "bid to insert an unsold task into a robot's route wins (minisum)",
                        [] { return std::make_unique<SsiAuctionAllocator>(); }));
  list.push_back(routes("greedy-online",
                        "the online baseline: an idle robot takes the nearest unassigned task, "
                        "played out over route length",
                        [] { return std::make_unique<GreedyOnlineAllocator>(); }));
  return list;
}

}  // namespace garcia::alloc
