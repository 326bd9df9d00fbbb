// Stall and loss events end to end (src/episode/event_effects.*, episode_rig.cc): real MuJoCo
// physics, agent threads, the built-in host and loopback sockets in lockstep. A stall jams a
// robot's wheels and its body reports STALL; a loss burst drops messages only in its window.
// Ports 27100-27149, distinct per TEST.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "episode/episode.h"
#include "episode/mission_json.h"
#include "episode/result_json.h"
#include "episode/scenario_json.h"
#include "test_support.h"
#include "test_options.h"

namespace garcia::episode {
namespace {

using testing::TempDir;

class MissionEventsTest : public testing::NoMujocoWarnings {};

EventSpec stall(double at_s, int robot, double for_s) {
  EventSpec e;
  e.at_s = at_s;
  e.kind = EventKind::kStall;
  e.robot = robot;
  e.for_s = for_s;
  return e;
}

EventSpec loss(double at_s, double for_s, double p) {
  EventSpec e;
  e.at_s = at_s;
  e.kind = EventKind::kLoss;
  e.for_s = for_s;
  e.p = p;
  return e;
}

// The shipped robot-failure mission (3 robots, 3 targets, hungarian, thesis-grid, on-idle)
// with `events` instead of its failure; `later` adds a fourth target appearing at 15 s, so a
// second round follows the first.
Scenario mission(int udp, const std::string& dir, std::vector<EventSpec> events,
                 bool later = false) {
  Scenario s = testing::shipped_scenario("robot-failure.json", udp, dir);
  s.events = std::move(events);
  if (later) {
    s.timing.assign(s.targets.size(), TargetTiming{});
    s.targets.push_back(Cell{7, 2});
    TargetTiming t;
    t.appear_s = 15;
    s.timing.push_back(t);
  }
  return s;
}

// Every target served by a robot its decisions sent there.
void expect_all_served(const EpisodeResult& r) {
  for (const MissionTargetOut& t : r.mission.targets) {
    ASSERT_TRUE(t.served_s.has_value()) << "target " << t.index << " never served";
    ASSERT_TRUE(t.served_by.has_value());
    const auto& tasks = r.mission.robots[static_cast<std::size_t>(*t.served_by)].tasks;
    EXPECT_NE(std::find(tasks.begin(), tasks.end(), t.index), tasks.end()) << t.index;
  }
}

// The sim times of the message log's records with this verdict (and type, if given).
std::vector<double> log_times(const std::string& path, const std::string& verdict,
                              const std::string& type = "") {
  std::vector<double> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j.at("verdict") == verdict && (type.empty() || j.at("type") == type)) {
      out.push_back(j.at("sim_s").get<double>());
    }
  }
  return out;
}

TEST_F(MissionEventsTest, AStalledRobotReportsStallStaysPutAndItsTargetIsServedLater) {
  TempDir tmp("events-stall");
  constexpr double kAt = 6, kFor = 12;
  const Scenario s = mission(27100, tmp.str(), {stall(kAt, 1, kFor)});
  const EpisodeRun run = run_episode(s, testing::test_options());
  const EpisodeResult& r = run.result;
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  expect_all_served(r);
  // Robot 1 was driving at 6 s: its body ended the move STALL within the time its profile needs
  // to lead the blocked wheels by the stall error.
  const MissionRobotOut& mr = r.mission.robots[1];
  ASSERT_FALSE(mr.tasks.empty());
  ASSERT_FALSE(mr.stops.empty()) << "no stop in robot 1's drives";
  const MissionStopOut& st = mr.stops.front();
  EXPECT_EQ(st.status, "STALL");
  EXPECT_EQ(st.task, mr.tasks[0]);
  EXPECT_GE(st.ended_s, kAt);
  EXPECT_LT(st.ended_s, kAt + 1.0);
  EXPECT_GE(r.robots[1].stops, 1);
  // While its wheels were jammed it did not move (ground truth, trajectory samples).
  std::vector<TrajectorySample> held;
  for (const TrajectorySample& t : run.trajectory) {
    if (t.robot == 1 && t.t >= kAt + 0.5 && t.t < kAt + kFor) held.push_back(t);
  }
  ASSERT_GT(held.size(), 50u);
  double moved = 0;
  for (const TrajectorySample& p : held) {
    moved = std::max(moved, std::hypot(p.x - held.front().x, p.y - held.front().y));
  }
  std::printf("robot 1 jammed %.0f..%.0f s: moved %.5f m\n", kAt, kAt + kFor, moved);
  EXPECT_LT(moved, 0.01);
  // Its first target was not served by that drive: a later round gave it out again.
  const MissionTargetOut& t = r.mission.targets[static_cast<std::size_t>(mr.tasks[0])];
  EXPECT_GT(*t.served_s, st.ended_s);
  EXPECT_GE(t.reassigned, 1);
  EXPECT_GE(r.mission.rounds, 2);
  EXPECT_GT(mr.wasted_m, 0.1);  // it drove toward the target before the stall
  write_episode_outputs(run);
  EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
}

// A stall of a failed robot jams it too (it recovers jammed and its first moves stall); two
// overlapping stalls of one robot jam it from the first start to the last end.
TEST_F(MissionEventsTest, StallOfAFailedRobotAndOverlappingStallsRunAndTheMissionCompletes) {
  TempDir tmp("events-stall-failed");
  EventSpec fail;
  fail.at_s = 4;
  fail.kind = EventKind::kFail;
  fail.robot = 0;
  EventSpec recover = fail;
  recover.at_s = 8;
  recover.kind = EventKind::kRecover;
  const Scenario s =
      mission(27102, tmp.str(), {fail, stall(5, 0, 4), stall(6, 2, 4), stall(8, 2, 6), recover});
  const EpisodeRun run = run_episode(s, testing::test_options());
  const EpisodeResult& r = run.result;
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  expect_all_served(r);
  // Robot 2 is jammed 6..14 s (the union): it does not move in that span.
  std::vector<TrajectorySample> held;
  for (const TrajectorySample& t : run.trajectory) {
    if (t.robot == 2 && t.t >= 6.5 && t.t < 14) held.push_back(t);
  }
  ASSERT_FALSE(held.empty());
  for (const TrajectorySample& p : held) {
    EXPECT_LT(std::hypot(p.x - held.front().x, p.y - held.front().y), 0.01);
  }
  const auto& s2 = r.mission.robots[2].stops;
  EXPECT_TRUE(std::any_of(s2.begin(), s2.end(), [](const MissionStopOut& st) {
    return st.status == "STALL" && st.ended_s >= 6 && st.ended_s < 14;
  }));
}

// A burst of p = 0.5 for 5 s over the second round's decision: drops only in the window,
// counted in result.json, the mission completes, and the same seed gives the same run.
TEST_F(MissionEventsTest, LossBurstDropsOnlyInItsWindowAndRepeatsExactly) {
  // First the lossless run, to find the second round's BEGIN.
  TempDir base_dir("events-loss-base");
  Scenario s = mission(27110, base_dir.str(), {}, true);
  s.outputs.messages = true;
  const EpisodeResult base = run_episode(s, testing::test_options()).result;
  ASSERT_EQ(base.outcome, Outcome::kCompleted) << base.reason;
  EXPECT_EQ(base.messages.dropped, 0u);
  const std::vector<double> begins =
      log_times(base_dir.file("messages.jsonl"), "sent", "CONTROL.BEGIN");
  double round2 = -1;
  for (double t : begins) {
    if (t > begins.front() + 1) {
      round2 = t;
      break;
    }
  }
  ASSERT_GT(round2, 10) << "no second round after the setup";
  std::printf("lossless: %d rounds, makespan %.1f s, %llu messages\n", base.mission.rounds,
              base.mission.makespan_s.value_or(0),
              static_cast<unsigned long long>(base.messages.total));
  const double at = std::floor(round2) - 1, for_s = 5;
  std::printf("second round's BEGIN at %.2f s: burst %.0f..%.0f s\n", round2, at, at + for_s);

  TempDir a("events-loss-a"), b("events-loss-b");
  s = mission(27112, a.str(), {loss(at, for_s, 0.5)}, true);
  s.outputs.messages = true;
  const EpisodeRun first = run_episode(s, testing::test_options());
  const EpisodeResult& r = first.result;
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  expect_all_served(r);
  const std::vector<double> drops = log_times(a.file("messages.jsonl"), "dropped");
  std::printf("dropped %zu messages (result.json: %llu), %d rounds, makespan %.1f s\n",
              drops.size(), static_cast<unsigned long long>(r.messages.dropped), r.mission.rounds,
              r.mission.makespan_s.value_or(0));
  ASSERT_FALSE(drops.empty());
  EXPECT_EQ(drops.size(), r.messages.dropped);
  for (double t : drops) {
    EXPECT_GE(t, at);
    EXPECT_LT(t, at + for_s);
  }
  // About half of what arrived in the window was dropped.
  const std::vector<double> received = log_times(a.file("messages.jsonl"), "received");
  const auto in_window = std::count_if(received.begin(), received.end(),
                                       [&](double t) { return t >= at && t < at + for_s; });
  const double rate = static_cast<double>(drops.size()) /
                      static_cast<double>(drops.size() + static_cast<std::size_t>(in_window));
  std::printf("drop rate in the window: %.3f\n", rate);
  EXPECT_GT(rate, 0.3);
  EXPECT_LT(rate, 0.7);
  // A burst after the setup leaves the host's sending alone: no setup repeats.
  EXPECT_EQ(r.decision.host_resends, 0);
  write_episode_outputs(first);
  EXPECT_EQ(testing::schema_errors("result.schema.json", a.file("result.json")), "");

  s.outputs.dir = b.str();
  s.network.udp_port = 27114;
  s.network.tcp_port = 27115;
  const EpisodeRun second = run_episode(s, testing::test_options());
  nlohmann::json j1 = without_run_dependent(to_json(first.result));
  nlohmann::json j2 = without_run_dependent(to_json(second.result));
  for (nlohmann::json* j : {&j1, &j2}) {  // the ports and directory differ by design
    (*j)["scenario"].erase("network");
    (*j)["scenario"].erase("outputs");
  }
  EXPECT_EQ(j1, j2);
  EXPECT_EQ(log_times(b.file("messages.jsonl"), "dropped"), drops);
}

// A burst over the setup: the host repeats its setup until 10 s past the burst's end, so every
// robot gets its MAP, LOC, TAR and BEGIN and the mission completes.
TEST_F(MissionEventsTest, LossBurstOverTheSetupStretchesTheHostsResend) {
  TempDir tmp("events-loss-setup");
  Scenario s = mission(27120, tmp.str(), {loss(0, 3, 0.5)});
  const EpisodeResult r = run_episode(s, testing::test_options()).result;
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  expect_all_served(r);
  EXPECT_GT(r.messages.dropped, 0u);
  EXPECT_GE(r.decision.host_resends, 10);  // every second for 13 s after BEGIN, minus slack
}

// Every robot fails at 3 s with no recover event: nobody is left to serve the open targets, so
// the mission ends then (not at its time limit) and says who failed when.
TEST_F(MissionEventsTest, EveryRobotFailedForGoodEndsTheMissionAtOnce) {
  TempDir tmp("events-all-failed");
  std::vector<EventSpec> events;
  for (int robot = 0; robot < 3; ++robot) {
    EventSpec fail;
    fail.at_s = 3;
    fail.kind = EventKind::kFail;
    fail.robot = robot;
    events.push_back(fail);
  }
  const EpisodeResult r =
      run_episode(mission(27130, tmp.str(), events), testing::test_options()).result;
  EXPECT_EQ(r.outcome, Outcome::kNotReached) << r.reason;
  EXPECT_LT(r.sim_time_s, 4.0) << r.reason;  // the tick after the failures, far from the limit
  EXPECT_EQ(r.reason.rfind("every robot had finished at ", 0), 0u) << r.reason;
  for (const char* who : {"robot 0 (", "robot 1 (", "robot 2 ("}) {
    EXPECT_NE(r.reason.find(std::string(who)), std::string::npos) << r.reason;
  }
  EXPECT_NE(r.reason.find("failed at 3.0"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find(" s, no recover event"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("open targets"), std::string::npos) << r.reason;
}

TEST(MissionEventsErrors, BadStallAndLossEventsNameTheField) {
  Scenario s =
      load_scenario_file((testing::source_dir() / "scenarios/robot-failure.json").string());
  auto error_of = [&](std::vector<EventSpec> events) {
    Scenario t = s;
    t.events = std::move(events);
    try {
      check_scenario(t);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of({stall(1, 3, 2)}).find("events[0].robot"), std::string::npos);
  EXPECT_NE(error_of({stall(1, 0, -2)}).find("events[0].for_s"), std::string::npos);
  EXPECT_NE(error_of({loss(1, 2, 1.0)}).find("events[0].p"), std::string::npos);
  EXPECT_NE(error_of({loss(1, 0, 0.5)}).find("events[0].for_s"), std::string::npos);
  EXPECT_NE(error_of({loss(3, 1, 0.5), stall(1, 0, 1)}).find("events[1].at_s"), std::string::npos);
  EXPECT_EQ(error_of({stall(1, 0, 2), stall(1.5, 0, 2), loss(2, 1, 0.2), loss(2.5, 1, 0.3)}), "");
}

}  // namespace
}  // namespace garcia::episode
