// Tests of src/episode/mission_json.*: per-target appear_s / service_s, the mission block and
// the events timeline, each bad value rejected with the field named; no sockets.
#include "episode/mission_json.h"

#include <gtest/gtest.h>

#include <functional>

#include "episode/default_scenario.h"
#include "episode/scenario_json.h"

namespace garcia::episode {
namespace {

using nlohmann::json;

json base() {
  return json::parse(R"({
    "robots": [{"row": 9, "col": 0}, {"row": 9, "col": 7}],
    "targets": [{"row": 1, "col": 2}, {"row": 3, "col": 7}, {"row": 5, "col": 4}]
  })");
}

// The message parse_scenario throws for `j` ("" if it parses).
std::string error_of(const json& j) {
  try {
    parse_scenario(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MissionJson, DefaultsAreTheOneShotRun) {
  const Scenario s = parse_scenario(base());
  EXPECT_TRUE(s.timing.empty());
  EXPECT_EQ(s.mission.replan, Replan::kNone);
  EXPECT_EQ(s.mission.serve_radius_m, 0);
  EXPECT_EQ(s.mission.silence_timeout_s, 30);
  EXPECT_TRUE(s.events.empty());
  EXPECT_FALSE(is_mission(s));
  EXPECT_DOUBLE_EQ(serve_radius(s), s.reach_radius_m);
  // Written out as before: no mission, no events, targets without timing.
  const json out = to_json(s);
  EXPECT_FALSE(out.contains("mission"));
  EXPECT_FALSE(out.contains("events"));
  EXPECT_FALSE(out["targets"][0].contains("appear_s"));
  EXPECT_FALSE(is_mission(default_scenario()));
}

TEST(MissionJson, ReadsTimingPolicyAndEventsAndWritesThemBack) {
  json j = base();
  j["targets"][1]["appear_s"] = 20;
  j["targets"][2]["service_s"] = 3;
  j["mission"] = {{"replan", "on-idle"}, {"serve_radius_m", 0.15}, {"silence_timeout_s", 12}};
  j["events"] = json::parse(R"([
    {"at_s": 5, "kind": "fail", "robot": 1},
    {"at_s": 8, "kind": "stall", "robot": 0, "for_s": 2},
    {"at_s": 9, "kind": "recover", "robot": 1},
    {"at_s": 10, "kind": "cancel", "target": 2},
    {"at_s": 11, "kind": "loss", "for_s": 4, "p": 0.3}
  ])");
  const Scenario s = parse_scenario(j);
  ASSERT_EQ(s.timing.size(), 3u);
  EXPECT_EQ(timing_of(s, 0).appear_s, 0);
  EXPECT_EQ(timing_of(s, 1).appear_s, 20);
  EXPECT_EQ(timing_of(s, 2).service_s, 3);
  EXPECT_EQ(s.mission.replan, Replan::kOnIdle);
  EXPECT_DOUBLE_EQ(serve_radius(s), 0.15);
  EXPECT_EQ(s.mission.silence_timeout_s, 12);
  ASSERT_EQ(s.events.size(), 5u);
  EXPECT_EQ(s.events[0].kind, EventKind::kFail);
  EXPECT_EQ(s.events[0].robot, 1);
  EXPECT_EQ(s.events[1].for_s, 2);
  EXPECT_EQ(s.events[3].target, 2);
  EXPECT_EQ(s.events[4].p, 0.3);
  EXPECT_TRUE(is_mission(s));
  // Round trip: the written form reads back to the same scenario.
  const Scenario back = parse_scenario(to_json(s));
  EXPECT_EQ(to_json(back), to_json(s));
  EXPECT_EQ(back.events.size(), 5u);
  EXPECT_EQ(back.mission.replan, Replan::kOnIdle);
}

TEST(MissionJson, BadValuesNameTheField) {
  auto with = [](const std::function<void(json&)>& edit) {
    json j = base();
    j["mission"] = {{"replan", "on-idle"}};
    edit(j);
    return error_of(j);
  };
  EXPECT_NE(with([](json& j) { j["mission"]["replan"] = "sometimes"; }).find("mission.replan"),
            std::string::npos);
  EXPECT_NE(
      with([](json& j) { j["mission"]["serve_radius_m"] = -1; }).find("mission.serve_radius_m"),
      std::string::npos);
  EXPECT_NE(with([](json& j) {
              j["mission"]["silence_timeout_s"] = 0;
            }).find("mission.silence_timeout_s"),
            std::string::npos);
  EXPECT_NE(with([](json& j) { j["mission"]["typo"] = 1; }).find("mission.typo"),
            std::string::npos);
  EXPECT_NE(with([](json& j) { j["targets"][0]["appear_s"] = -2; }).find("targets[0].appear_s"),
            std::string::npos);
  EXPECT_NE(
      with([](json& j) { j["targets"][1]["service_s"] = "long"; }).find("targets[1].service_s"),
      std::string::npos);
  // Events: an unknown robot or target, a recover with no fail, a negative time, a stall with
  // no duration, a field of another kind, an unknown kind, out of order.
  auto event = [&](const char* text) {
    return with([&](json& j) { j["events"] = json::parse(text); });
  };
  EXPECT_NE(event(R"([{"at_s": 1, "kind": "fail", "robot": 2}])").find("events[0].robot"),
            std::string::npos);
  EXPECT_NE(event(R"([{"at_s": 1, "kind": "cancel", "target": 3}])").find("events[0].target"),
            std::string::npos);
  const std::string recover = event(R"([{"at_s": 1, "kind": "recover", "robot": 0}])");
  EXPECT_NE(recover.find("events[0].kind"), std::string::npos) << recover;
  EXPECT_NE(recover.find("no fail before it"), std::string::npos) << recover;
  EXPECT_NE(event(R"([{"at_s": -1, "kind": "fail", "robot": 0}])").find("events[0].at_s"),
            std::string::npos);
  EXPECT_NE(event(R"([{"at_s": 1, "kind": "stall", "robot": 0}])").find("events[0].for_s"),
            std::string::npos);
  EXPECT_NE(
      event(R"([{"at_s": 1, "kind": "stall", "robot": 0, "for_s": 0}])").find("events[0].for_s"),
      std::string::npos);
  EXPECT_NE(
      event(R"([{"at_s": 1, "kind": "cancel", "target": 0, "robot": 1}])").find("events[0].robot"),
      std::string::npos);
  EXPECT_NE(event(R"([{"at_s": 1, "kind": "explode"}])").find("events[0].kind"), std::string::npos);
  EXPECT_NE(event(R"([{"at_s": 1, "kind": "loss", "for_s": 1, "p": 1.5}])").find("events[0].p"),
            std::string::npos);
  EXPECT_NE(event(R"([{"at_s": 5, "kind": "fail", "robot": 0},
                      {"at_s": 2, "kind": "fail", "robot": 1}])")
                .find("events[1].at_s"),
            std::string::npos);
  EXPECT_NE(event(R"([{"at_s": 1, "kind": "fail", "robot": 0},
                      {"at_s": 2, "kind": "fail", "robot": 0}])")
                .find("events[1].kind"),
            std::string::npos);
  // A recover after its fail parses.
  EXPECT_EQ(event(R"([{"at_s": 1, "kind": "fail", "robot": 0},
                      {"at_s": 2, "kind": "recover", "robot": 0}])"),
            "");
}

TEST(MissionJson, ALaterTargetNeedsAReplanPolicy) {
  json j = base();
  j["targets"][2]["appear_s"] = 30;
  const std::string e = error_of(j);
  EXPECT_NE(e.find("targets[2].appear_s"), std::string::npos) << e;
  EXPECT_NE(e.find("mission.replan"), std::string::npos) << e;
  j["mission"] = {{"replan", "on-idle"}};
  EXPECT_EQ(error_of(j), "");
}

TEST(MissionJson, PolicyNamesRoundTrip) {
  for (Replan r : {Replan::kNone, Replan::kOnIdle, Replan::kAutonomous, Replan::kOnChange}) {
    EXPECT_EQ(parse_replan(to_string(r)), r);
  }
  EXPECT_FALSE(parse_replan("on_idle").has_value());
}

}  // namespace
}  // namespace garcia::episode
