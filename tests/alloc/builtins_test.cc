// The built-in registration list, through the registry the CLI and the agents use.
#include <gtest/gtest.h>

#include "alloc/registry.h"
#include "random_instances.h"

namespace garcia::alloc {
namespace {

TEST(Builtins, RegisteredInOrderWithDescriptions) {
  std::vector<std::string> names;
  for (const AllocatorInfo& i : registered_allocators()) {
    names.push_back(i.name);
    EXPECT_FALSE(i.description.empty());
    EXPECT_EQ(i.source, "built-in");
  }
  EXPECT_EQ(names,
            (std::vector<std::string>{"column-decided", "column-decided-corrected",
                                      "coupled-selection", "coupled-selection-thesis", "hungarian",
                                      "auction", "greedy", "cbba", "ssi-auction", "greedy-online"}));
}

TEST(Builtins, EveryCorrectedAllocatorIsAlwaysValid) {
  AllocatorRegistry reg;
  for (const std::string name : {"column-decided-corrected", "hungarian", "auction", "greedy"}) {
    auto a = reg.make(name);
    Rng rng(51);
    for (int t = 0; t < 1000; ++t) {
      const auto in = testing::random_instance(rng);
      const Solution s = a->solve(in.costs);
      ASSERT_TRUE(is_valid(s.assignment, in.n, in.m))
          << name << ": " << validity_problem(s.assignment, in.n, in.m);
    }
  }
}

TEST(Builtins, DistributedOnesAreMarked) {
  AllocatorRegistry reg;
  EXPECT_TRUE(reg.find("auction")->distributed);
  EXPECT_EQ(reg.find("auction")->wire, WireFormat::kBid);
  EXPECT_TRUE(reg.find("coupled-selection")->distributed);
  EXPECT_EQ(reg.find("coupled-selection")->wire, WireFormat::kXPref);
  EXPECT_FALSE(reg.find("hungarian")->distributed);
  EXPECT_NE(reg.make_distributed("coupled-selection-thesis"), nullptr);
  EXPECT_THROW(reg.make_distributed("greedy"), std::invalid_argument);
}

TEST(Builtins, UnknownNamesAndParamsAreRejected) {
  AllocatorRegistry reg;
  try {
    reg.make("simplex");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("known: column-decided"), std::string::npos);
  }
  EXPECT_THROW(reg.make("hungarian", {{"epsilon", "1"}}), std::invalid_argument);
  EXPECT_THROW(reg.make("coupled-selection", {{"beta", "abc"}}), std::invalid_argument);
  EXPECT_NO_THROW(reg.make("coupled-selection", {{"beta", "2"}}));
}

TEST(Builtins, RouteAllocatorsAreMarkedAndMadeByName) {
  AllocatorRegistry reg;
  for (const std::string name : {"ssi-auction", "greedy-online"}) {
    ASSERT_NE(reg.find(name), nullptr) << name;
    EXPECT_TRUE(reg.find(name)->routes);
    EXPECT_FALSE(reg.find(name)->distributed);
    EXPECT_EQ(kind_of(*reg.find(name)), "routes, centralized");
    EXPECT_NE(reg.make_routes(name), nullptr);
    EXPECT_THROW(reg.make_routes(name, {{"epsilon", "1"}}), std::invalid_argument);
    EXPECT_THROW(reg.make_distributed(name), std::invalid_argument);
    try {  // a one-shot decision cannot run it: it says what it needs
      reg.make(name);
      FAIL() << name;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("plans routes"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("needs a mission"), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(reg.find("hungarian")->routes);
  EXPECT_THROW(reg.make_routes("simplex"), std::invalid_argument);
}

TEST(Builtins, EveryOneTargetAllocatorRunsAsARouteAllocator) {
  AllocatorRegistry reg;
  Rng rng(77);
  std::vector<RouteProblem> problems;
  for (int t = 0; t < 20; ++t) {
    const auto in = testing::random_instance(rng);
    problems.push_back({in.costs, CostMatrix(in.m, in.m, 1.0)});
  }
  for (const AllocatorInfo& info : reg.list()) {
    if (info.routes) continue;
    auto one = reg.make(info.name);
    auto routes = reg.make_routes(info.name);
    for (const RouteProblem& p : problems) {
      const RouteSolution s = routes->solve(p);
      EXPECT_EQ(s.routes, routes_from_assignment(one->solve(p.robot_task).assignment)) << info.name;
    }
  }
}

}  // namespace
}  // namespace garcia::alloc
