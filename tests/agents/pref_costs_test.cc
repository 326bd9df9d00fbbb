// Tests of src/agents/pref_costs.*: a robot's PREF values under allocator.costs "euclidean"
// (the thesis's cell distance) and "path" (the planner's path cost, pivots included), a target
// no path reaches, and that such a value survives the wire.
#include "agents/pref_costs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <variant>

#include "alloc/costs.h"
#include "net/codec.h"

namespace garcia::agents {
namespace {

plan::PlanRequest from(net::Cell start, net::Dir facing = net::Dir::kN) {
  plan::PlanRequest r;
  r.grid = maps::GridSpec{10, 8, 0.5};
  r.start = start;
  r.facing = facing;
  return r;
}

// Metres moved and radians pivoted by a plan.
std::pair<double, double> travel(const plan::Plan& p) {
  double moved = 0, turned = 0;
  for (const plan::MotionStep& s : p.steps) {
    if (s.kind == BehaviorKind::kMove) moved += std::abs(s.value);
    if (s.kind == BehaviorKind::kPivot) turned += std::abs(s.value);
  }
  return {moved, turned};
}

TEST(PrefCosts, EuclideanIsTheThesisCellDistance) {
  const auto planner = plan::make_planner("thesis-grid");
  const std::vector<net::Cell> targets = {{0, 0}, {5, 2}, {9, 7}};
  const std::vector<double> c = own_costs("euclidean", *planner, from({9, 7}), targets);
  ASSERT_EQ(c.size(), 3u);
  for (std::size_t j = 0; j < targets.size(); ++j) {
    EXPECT_EQ(c[j], alloc::cell_distance({9, 7}, targets[j])) << j;
  }
  EXPECT_EQ(c[2], 0.0);
}

TEST(PrefCosts, PathCostsOfAThesisGridPlanIncludeItsPivots) {
  const auto planner = plan::make_planner("thesis-grid");
  const std::vector<net::Cell> targets = {{0, 7}, {5, 2}};
  const std::vector<double> c = own_costs("path", *planner, from({9, 7}), targets);
  ASSERT_EQ(c.size(), 2u);
  // Straight North, facing North: 9 cells of 0.5 m, no pivot.
  EXPECT_NEAR(c[0], 4.5, 1e-12);
  // Up and to the left: diagonals and pivots; each radian pivoted costs half the track.
  plan::PlanRequest r = from({9, 7});
  r.target = {5, 2};
  const plan::Plan plan = planner->plan(r);
  const auto [moved, turned] = travel(plan);
  EXPECT_GT(turned, 0.0);
  EXPECT_NEAR(c[1], moved + plan::kPivotMetresPerRadian * turned, 1e-12);
  EXPECT_NEAR(c[1], plan::path_cost_m(plan), 1e-12);
  EXPECT_GT(c[1], moved);
}

TEST(PrefCosts, PathCostsDependOnTheStartFacing) {
  // The direct planner turns toward the target and drives: facing it costs only the metres.
  const auto planner = plan::make_planner("direct");
  const std::vector<net::Cell> east = {{5, 7}};
  const double facing_east = own_costs("path", *planner, from({5, 5}, net::Dir::kE), east)[0];
  const double facing_north = own_costs("path", *planner, from({5, 5}, net::Dir::kN), east)[0];
  EXPECT_NEAR(facing_east, 1.0, 1e-9);
  EXPECT_NEAR(facing_north - facing_east, plan::kPivotMetresPerRadian * std::numbers::pi / 2, 1e-9);
}

// A planner that finds no path anywhere (as a map-aware one would behind a wall).
class NoPathPlanner : public plan::Planner {
 public:
  std::string name() const override { return "no-path"; }
  plan::Plan plan(const plan::PlanRequest& r) const override {
    plan::validate_request(r);
    plan::Plan p;
    p.reachable = false;
    p.why = "walled in";
    return p;
  }
};

TEST(PrefCosts, AnUnreachableTargetCostsALargeFiniteValueThatTravelsInAPref) {
  const NoPathPlanner planner;
  const std::vector<double> c = own_costs("path", planner, from({0, 0}), {{3, 3}, {0, 1}});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0], kUnreachableCostM);
  EXPECT_EQ(c[1], kUnreachableCostM);
  // With a tie-break added, in a PREF as the thesis formats floats (6 significant digits):
  // the value reads back finite, and still far above any path on a 100 x 100 map.
  net::QueryPref pref;
  pref.entries.push_back({static_cast<float>(kUnreachableCostM + 0.0042), "t0", 0});
  pref.entries.push_back({static_cast<float>(3.14159 + 0.0042), "t1", 1});
  const std::string bytes = net::format_message({"127.0.0.10", pref});
  const net::ParseResult back = net::parse_message(bytes);
  ASSERT_TRUE(back.ok()) << back.reason << " in " << bytes;
  const auto& got = std::get<net::QueryPref>(back.message.body).entries;
  ASSERT_EQ(got.size(), 2u);
  EXPECT_TRUE(std::isfinite(got[0].value));
  EXPECT_NEAR(got[0].value, kUnreachableCostM, 1.0);
  EXPECT_GT(got[0].value, 100 * 100 * 0.5 * std::numbers::sqrt2);
  EXPECT_NEAR(got[1].value, 3.14579, 1e-5);
}

TEST(PrefCosts, RefusesUnknownCostsAndBadRequests) {
  const auto planner = plan::make_planner("thesis-grid");
  EXPECT_THROW(own_costs("manhattan", *planner, from({0, 0}), {{1, 1}}), std::invalid_argument);
  EXPECT_THROW(own_costs("path", *planner, from({0, 0}), {{10, 1}}), std::invalid_argument);
  EXPECT_TRUE(is_cost_name("euclidean"));
  EXPECT_TRUE(is_cost_name("path"));
  EXPECT_FALSE(is_cost_name("Path"));
  EXPECT_EQ(cost_names(), (std::vector<std::string>{"euclidean", "path"}));
}

}  // namespace
}  // namespace garcia::agents
