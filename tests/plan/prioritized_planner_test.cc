#include "plan/prioritized_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "plan/astar_planner.h"
#include "core/rng.h"
#include "map_test_util.h"
#include "physics/motion_profile.h"

namespace garcia::plan {
namespace {

using testing::make_map;
constexpr double kPi = std::numbers::pi;
constexpr double kSample = 0.05;  // seconds between samples of the simulation
constexpr double kBody = 0.45;    // half-width of the robot's footprint, in squares

// Seconds a behaviour takes in the simulation.
double duration(const TeamPlanRequest& t, const MotionStep& s) {
  if (s.kind == BehaviorKind::kWheels) return s.value;
  const double metres =
      s.kind == BehaviorKind::kMove ? s.value : std::abs(s.value) * kPivotMetresPerRadian;
  return MotionProfile(metres, t.speed_mps, t.accel_mps2).duration();
}

// Plays every robot's plan from t = 0 with the trapezoidal profile (the time model the robots
// drive by) and records, every kSample seconds, the cells its square footprint overlaps; a
// robot stays where its plan ends. Independent of the planner's slots and reservation table.
using Visits =
    std::map<std::pair<int, int>, std::vector<std::pair<int, int>>>;  // cell -> (robot, sample)
Visits simulate(const TeamPlanRequest& t, const std::vector<Plan>& plans, int samples) {
  Visits out;
  for (size_t i = 0; i < plans.size(); ++i) {
    const TeamMember& m = t.members[i];
    double yaw = m.start_yaw ? *m.start_yaw : kPi / 2;
    double x = m.start.col, y = m.start.row;  // in squares; y grows South
    size_t step = 0;
    double step_start = 0, sx = x, sy = y;
    for (int k = 0; k < samples; ++k) {
      const double now = k * kSample;
      while (step < plans[i].steps.size()) {  // finish the steps that are over by now
        const MotionStep& s = plans[i].steps[step];
        const double dur = duration(t, s);
        if (now < step_start + dur) {  // in this step
          if (s.kind == BehaviorKind::kMove) {
            const double d =
                MotionProfile(s.value, t.speed_mps, t.accel_mps2).position(now - step_start) /
                t.grid.square;
            x = sx + d * std::cos(yaw);
            y = sy - d * std::sin(yaw);
          }
          break;
        }
        if (s.kind == BehaviorKind::kPivot) yaw += s.value;
        if (s.kind == BehaviorKind::kMove) {
          sx += s.value / t.grid.square * std::cos(yaw);
          sy -= s.value / t.grid.square * std::sin(yaw);
        }
        x = sx;
        y = sy;
        step_start += dur;
        ++step;
      }
      for (int r = static_cast<int>(std::floor(y - kBody + 0.5));
           r <= static_cast<int>(std::floor(y + kBody + 0.5)); ++r) {
        for (int c = static_cast<int>(std::floor(x - kBody + 0.5));
             c <= static_cast<int>(std::floor(x + kBody + 0.5)); ++c) {
          out[{r, c}].push_back({static_cast<int>(i), k});
        }
      }
    }
  }
  return out;
}

// The first pair of robots found in one cell less than `margin` seconds apart (a 0.05 s
// allowance for sampling), as text; "" if none.
std::string conflict(const TeamPlanRequest& t, const std::vector<Plan>& plans, double margin) {
  double end = 0;
  for (const auto& p : plans) {
    double d = 0;
    for (const auto& s : p.steps) d += duration(t, s);
    end = std::max(end, d);
  }
  const int samples = static_cast<int>((end + margin + 5) / kSample);
  const int window = static_cast<int>(std::lround((margin - kSample) / kSample));
  for (const auto& [cell, visits] : simulate(t, plans, samples)) {
    std::map<int, std::vector<int>> by_robot;  // robot -> its samples in the cell, ascending
    for (const auto& [robot, k] : visits) by_robot[robot].push_back(k);
    for (auto a = by_robot.begin(); a != by_robot.end(); ++a) {
      for (auto b = std::next(a); b != by_robot.end(); ++b) {
        size_t i = 0, j = 0;  // closest pair of samples by merging the two sorted lists
        while (i < a->second.size() && j < b->second.size()) {
          const int ka = a->second[i], kb = b->second[j];
          if (std::abs(ka - kb) < window) {
            return "robots " + std::to_string(a->first) + " and " + std::to_string(b->first) +
                   " in cell " + std::to_string(cell.first) + "," + std::to_string(cell.second) +
                   " at " + std::to_string(ka * kSample) + " s and " +
                   std::to_string(kb * kSample) + " s";
          }
          (ka < kb ? i : j)++;
        }
      }
    }
  }
  return "";
}

TeamPlanRequest team(const maps::GridSpec& grid, const maps::OccupancyMap* map,
                     const std::vector<Cell>& targets) {
  TeamPlanRequest t;
  t.grid = grid;
  t.occupancy = map;
  t.targets = targets;
  return t;
}

PlanRequest one(const maps::GridSpec& grid, Cell start, maps::Dir facing, Cell target) {
  PlanRequest r;
  r.grid = grid;
  r.start = start;
  r.facing = facing;
  r.target = target;
  return r;
}

TeamMember member(const std::string& address, Cell start, int target) {
  TeamMember m;
  m.address = address;
  m.start = start;
  m.target = target;
  return m;
}

TEST(PrioritizedPlanner, SwappedPairPassesWithoutMeeting) {
  const maps::OccupancyMap m = make_map(3, 5);
  TeamPlanRequest t = team(maps::GridSpec{3, 5, 0.5}, &m, {{1, 4}, {1, 0}});
  t.members = {member("127.0.0.10", {1, 0}, 0), member("127.0.0.11", {1, 4}, 1)};
  const auto plans = PrioritizedPlanner().plan_team(t);
  ASSERT_EQ(plans.size(), 2u);
  bool left_the_row = false;
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(plans[i].reachable);
    EXPECT_EQ(plans[i].why, "");
    EXPECT_EQ(plans[i].cells.front(), t.members[i].start);
    EXPECT_EQ(plans[i].cells.back(), t.targets[static_cast<size_t>(t.members[i].target)]);
    for (const auto& c : plans[i].cells) left_the_row |= c.row != 1;
  }
  EXPECT_TRUE(left_the_row) << "one of them must step out of the row to let the other by";
  EXPECT_EQ(conflict(t, plans, t.margin_s), "");
  // The same pair planned alone by astar would meet head-on: the check can fail.
  std::vector<Plan> alone;
  for (const auto& mem : t.members) {
    PlanRequest r = one(t.grid, mem.start, mem.facing, t.targets[static_cast<size_t>(mem.target)]);
    r.occupancy = &m;
    alone.push_back(AStarPlanner().plan(r));
  }
  EXPECT_NE(conflict(t, alone, t.margin_s), "");
}

TEST(PrioritizedPlanner, EightRobotsEightTargetsOverTwentySeeds) {
  const maps::OccupancyMap m = make_map(10, 8);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    std::vector<Cell> all;
    for (int r = 0; r < 10; ++r) {
      for (int c = 0; c < 8; ++c) all.push_back({r, c});
    }
    auto draw = [&](std::vector<Cell>& pool) {
      const auto k =
          static_cast<size_t>(rng.uniform_int(0, static_cast<std::int64_t>(pool.size()) - 1));
      const Cell c = pool[k];
      pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(k));
      return c;
    };
    std::vector<Cell> starts_pool = all, targets_pool = all;
    TeamPlanRequest t = team(maps::GridSpec{10, 8, 0.5}, &m, {});
    for (int i = 0; i < 8; ++i) t.targets.push_back(draw(targets_pool));
    for (int i = 0; i < 8; ++i) {
      TeamMember mem = member("127.0.0." + std::to_string(10 + i), draw(starts_pool), 7 - i);
      mem.start_yaw = rng.uniform(-kPi, kPi);
      t.members.push_back(mem);
    }
    const auto plans = PrioritizedPlanner().plan_team(t);
    ASSERT_EQ(plans.size(), 8u);
    for (size_t i = 0; i < 8; ++i) {
      EXPECT_TRUE(plans[i].reachable) << "seed " << seed << " robot " << i;
      EXPECT_EQ(plans[i].why, "") << "seed " << seed << " robot " << i;
      EXPECT_EQ(plans[i].cells.back(), t.targets[static_cast<size_t>(t.members[i].target)]);
    }
    EXPECT_EQ(conflict(t, plans, t.margin_s), "") << "seed " << seed;
  }
}

TEST(PrioritizedPlanner, SamePlansWhateverTheMemberOrder) {
  const maps::OccupancyMap m = make_map(6, 6, {{{2, 2}, "box"}, {{3, 3}, "box"}});
  TeamPlanRequest t = team(maps::GridSpec{6, 6, 0.5}, &m, {{5, 5}, {0, 0}, {0, 5}, {5, 0}});
  t.members = {member("127.0.0.9", {0, 0}, 0), member("127.0.0.10", {5, 5}, 1),
               member("127.0.0.100", {5, 0}, 2), member("127.0.0.11", {0, 5}, 3)};
  const auto first = PrioritizedPlanner().plan_team(t);
  TeamPlanRequest shuffled = t;
  std::reverse(shuffled.members.begin(), shuffled.members.end());
  std::swap(shuffled.members[0], shuffled.members[2]);
  const auto second = PrioritizedPlanner().plan_team(shuffled);
  for (size_t i = 0; i < t.members.size(); ++i) {
    for (size_t j = 0; j < t.members.size(); ++j) {
      if (shuffled.members[j].address != t.members[i].address) continue;
      EXPECT_EQ(first[i].steps, second[j].steps) << t.members[i].address;
      EXPECT_EQ(first[i].cells, second[j].cells) << t.members[i].address;
    }
  }
  EXPECT_EQ(conflict(t, first, t.margin_s), "");
}

TEST(PrioritizedPlanner, TargetOnAnotherRobotsStart) {
  // 127.0.0.10 (first in priority) goes where 127.0.0.11 stands; .11 must get out of the way
  // first, and .10 must wait until it has.
  const maps::OccupancyMap m = make_map(4, 6);
  TeamPlanRequest t = team(maps::GridSpec{4, 6, 0.5}, &m, {{0, 3}, {3, 3}});
  t.members = {member("127.0.0.10", {0, 0}, 0), member("127.0.0.11", {0, 3}, 1)};
  const auto plans = PrioritizedPlanner().plan_team(t);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(plans[i].reachable);
    EXPECT_EQ(plans[i].why, "");
    EXPECT_EQ(plans[i].cells.back(), t.targets[static_cast<size_t>(t.members[i].target)]);
  }
  EXPECT_EQ(conflict(t, plans, t.margin_s), "");
}

TEST(PrioritizedPlanner, UnreachableTargetLeavesTheOthersPlanned) {
  const maps::OccupancyMap m = make_map(5, 5, {{{4, 4}, "box_b"}});
  TeamPlanRequest t = team(maps::GridSpec{5, 5, 0.5}, &m, {{4, 4}, {0, 4}});
  t.members = {member("127.0.0.10", {0, 0}, 0), member("127.0.0.11", {4, 0}, 1),
               member("127.0.0.12", {2, 2}, -1)};  // no target: stays on (2,2)
  const auto plans = PrioritizedPlanner().plan_team(t);
  EXPECT_FALSE(plans[0].reachable);
  EXPECT_TRUE(plans[0].steps.empty());
  EXPECT_NE(plans[0].why.find("blocked by 'box_b'"), std::string::npos) << plans[0].why;
  EXPECT_TRUE(plans[1].reachable);
  EXPECT_EQ(plans[1].cells.back(), (Cell{0, 4}));
  EXPECT_TRUE(plans[2].steps.empty());
  EXPECT_EQ(plans[2].cells, (std::vector<Cell>{{2, 2}}));
  for (const auto& c : plans[1].cells) EXPECT_NE(c, (Cell{2, 2})) << "goes around the robot";
  EXPECT_EQ(conflict(t, plans, t.margin_s), "");
}

TEST(PrioritizedPlanner, NoWayPastFallsBackToAstarWithANote) {
  // A one-row corridor: the two cannot pass each other. The planner must neither throw nor
  // loop; both follow their plain astar paths and say why.
  const maps::OccupancyMap m = make_map(1, 3);
  TeamPlanRequest t = team(maps::GridSpec{1, 3, 0.5}, &m, {{0, 2}, {0, 0}});
  t.members = {member("127.0.0.10", {0, 0}, 0), member("127.0.0.11", {0, 2}, 1)};
  const auto plans = PrioritizedPlanner().plan_team(t);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(plans[i].reachable);
    EXPECT_EQ(plans[i].cells.back(), t.targets[static_cast<size_t>(t.members[i].target)]);
    EXPECT_NE(plans[i].why.find("following the plain astar path"), std::string::npos)
        << plans[i].why;
  }
}

TEST(PrioritizedPlanner, WaitsAreWheelStepsAndSingleRobotIsAstar) {
  const maps::OccupancyMap m = make_map(5, 5);
  // .10 crosses the column that .11 drives down; one of them has to wait or detour.
  TeamPlanRequest t = team(maps::GridSpec{5, 5, 0.5}, &m, {{2, 4}, {4, 2}});
  t.members = {member("127.0.0.10", {2, 0}, 0), member("127.0.0.11", {0, 2}, 1)};
  t.members[0].facing = maps::Dir::kE;
  t.members[1].facing = maps::Dir::kS;
  const auto plans = PrioritizedPlanner().plan_team(t);
  EXPECT_EQ(conflict(t, plans, t.margin_s), "");
  for (const auto& p : plans) {
    for (const auto& s : p.steps) {
      EXPECT_TRUE(s.kind != BehaviorKind::kWheels || s.value > 0);
    }
    ASSERT_FALSE(p.steps.empty());
    EXPECT_NE(p.steps.back().kind, BehaviorKind::kWheels) << "no wait after arriving";
  }
  PlanRequest r = one(t.grid, {2, 0}, maps::Dir::kE, {2, 4});
  r.occupancy = &m;
  EXPECT_EQ(PrioritizedPlanner().plan(r).steps, AStarPlanner().plan(r).steps);
  auto p = make_planner("prioritized");
  EXPECT_TRUE(p->plans_team());
  EXPECT_TRUE(p->uses_map());
}

TEST(PrioritizedPlanner, RejectsBadRequests) {
  TeamPlanRequest t = team(maps::GridSpec{5, 5, 0.5}, nullptr, {{0, 9}});
  t.members = {member("127.0.0.10", {0, 0}, 0)};
  EXPECT_THROW(PrioritizedPlanner().plan_team(t), std::invalid_argument);
  t.targets = {{0, 4}};
  t.speed_mps = 0;
  EXPECT_THROW(PrioritizedPlanner().plan_team(t), std::invalid_argument);
  t.speed_mps = 0.2;
  t.margin_s = -1;
  EXPECT_THROW(PrioritizedPlanner().plan_team(t), std::invalid_argument);
}

}  // namespace
}  // namespace garcia::plan
