// Checks shared by the mission tests (tests/episode/mission_*_test.cc) on a finished run.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "episode/episode.h"
#include "episode/result_json.h"
#include "test_support.h"
#include "test_options.h"

namespace garcia::episode::testing {

// Every target served once, by a robot that was sent to it; the totals agree with the targets.
inline void expect_all_served_once(const EpisodeResult& r) {
  const MissionOut& m = r.mission;
  ASSERT_EQ(m.targets.size(), r.scenario.targets.size());
  int tasks = 0, reassigned = 0;
  for (const MissionRobotOut& ro : m.robots) tasks += static_cast<int>(ro.tasks.size());
  double last = 0;
  for (const MissionTargetOut& t : m.targets) {
    ASSERT_TRUE(t.served_s.has_value()) << "target " << t.index << " never served";
    ASSERT_TRUE(t.served_by.has_value());
    ASSERT_TRUE(t.first_assigned_s.has_value());
    EXPECT_GE(*t.first_assigned_s, t.appear_s) << "target " << t.index << " assigned early";
    EXPECT_GE(*t.served_s, *t.first_assigned_s);
    const auto& seq = m.robots[static_cast<std::size_t>(*t.served_by)].tasks;
    EXPECT_NE(std::find(seq.begin(), seq.end(), t.index), seq.end())
        << "target " << t.index << " served by robot " << *t.served_by << " not sent there";
    reassigned += t.reassigned;
    last = std::max(last, *t.served_s);
  }
  // Each assignment is a first one or a counted re-assignment (two robots never held one
  // target in one round).
  EXPECT_EQ(tasks, static_cast<int>(m.targets.size()) + reassigned);
  ASSERT_TRUE(m.makespan_s.has_value());
  EXPECT_DOUBLE_EQ(*m.makespan_s, last);
  EXPECT_LE(*m.makespan_s, r.sim_time_s + 1e-9);
  ASSERT_TRUE(m.messages_per_served.has_value());
  EXPECT_DOUBLE_EQ(*m.messages_per_served,
                   static_cast<double>(r.messages.total) / static_cast<double>(m.targets.size()));
}

// A shipped scenario (shipped_scenario) run under `replan`.
inline Scenario shipped_with(Replan replan, const std::string& name, int udp,
                             const std::string& dir) {
  Scenario s = shipped_scenario(name, udp, dir);
  s.mission.replan = replan;
  return s;
}

// Runs `s` twice, the second time into `other_dir`, expects the same result.json (wall fields
// aside) and returns the first run.
inline EpisodeRun expect_same_on_repeat(Scenario s, const std::string& other_dir) {
  EpisodeRun first = run_episode(s, testing::test_options());
  s.outputs.dir = other_dir;
  const EpisodeRun second = run_episode(s, testing::test_options());
  EXPECT_EQ(without_run_dependent(to_json(first.result)),
            without_run_dependent(to_json(second.result)));
  return first;
}

// The allocators every replan policy is tested with on the 12-task mission.
inline const std::vector<std::string> kMissionAllocators = {
    "hungarian", "column-decided-corrected", "auction", "ssi-auction", "greedy-online"};

// scenarios/mission-12-tasks.json under `replan` with `allocator` on ports udp, udp + 1. Route
// allocators drive with astar: their later legs cross robots parked on served tasks, which a
// map-aware planner goes around (docs/missions.md, "Routes").
inline Scenario twelve_tasks(Replan replan, const std::string& allocator, int udp,
                             const std::string& dir) {
  Scenario s = shipped_with(replan, "mission-12-tasks.json", udp, dir);
  s.allocator.name = allocator;
  if (allocator == "ssi-auction" || allocator == "greedy-online") s.planner = "astar";
  return s;
}

}  // namespace garcia::episode::testing
