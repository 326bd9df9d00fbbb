// Tests of src/episode/scenario_json.*: strict parsing, defaults, errors that name the field.
#include "episode/scenario_json.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "episode/default_scenario.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;

Catalog test_catalog() {
  return testing::small_catalog({"column-decided", "optimal"});
}

json minimal() {
  return json::parse(R"({"robots": [{"row": 9, "col": 0}, {"row": 9, "col": 2, "facing": "e"}],
                        "targets": [{"row": 1, "col": 0}, {"row": 5, "col": 5}]})");
}

// The message of the std::invalid_argument thrown by parsing + checking `j`, or "" if none.
std::string error_of(const json& j) {
  try {
    check_against(parse_scenario(j), test_catalog());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioJson, MinimalGetsDefaults) {
  const Scenario s = parse_scenario(minimal());
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].cell, (Cell{9, 0}));
  EXPECT_EQ(s.robots[0].facing, "N");
  EXPECT_EQ(s.robots[1].facing, "E");  // upper-cased as the host does
  EXPECT_EQ(s.arena, "thesis-10x8");
  EXPECT_EQ(s.allocator.name, "column-decided");
  EXPECT_EQ(s.allocator.costs, "euclidean");
  EXPECT_EQ(s.planner, "auto");  // the episode picks by the arena's occupancy map
  EXPECT_EQ(s.clock.mode, ClockMode::kLockstep);
  EXPECT_EQ(s.network.udp_port, 8025);
  EXPECT_EQ(s.network.tcp_port, 8100);
  EXPECT_EQ(s.outputs.dir, "out");
  EXPECT_DOUBLE_EQ(s.reach_radius_m, 0.10);
  EXPECT_NO_THROW(check_against(s, test_catalog()));
}

TEST(ScenarioJson, RoundTripsThroughJson) {
  json j = minimal();
  j["allocator"] = {{"name", "optimal"}, {"params", {{"x", 1}}}};
  j["clock"] = {{"mode", "realtime"}, {"rtf", 4.5}};
  j["network"] = {{"udp_port", 22001}, {"loss", 0.25}};
  j["seed"] = 77;
  j["reach_radius_m"] = 0.2;
  const Scenario a = parse_scenario(j);
  const Scenario b = parse_scenario(to_json(a));
  EXPECT_EQ(to_json(a), to_json(b));
  EXPECT_EQ(b.allocator.params["x"], 1);
  EXPECT_EQ(b.clock.mode, ClockMode::kRealtime);
  EXPECT_DOUBLE_EQ(b.clock.rtf, 4.5);
  EXPECT_EQ(b.network.udp_port, 22001);
  EXPECT_DOUBLE_EQ(b.network.loss, 0.25);
  EXPECT_EQ(b.seed, 77u);
  EXPECT_DOUBLE_EQ(b.reach_radius_m, 0.2);
}

TEST(ScenarioJson, AllocatorCostsAreReadCheckedAndEchoed) {
  json j = minimal();
  j["allocator"] = {{"name", "hungarian"}, {"costs", "path"}};
  const Scenario s = parse_scenario(j);
  EXPECT_EQ(s.allocator.costs, "path");
  EXPECT_EQ(to_json(s)["allocator"]["costs"], "path");
  EXPECT_EQ(parse_scenario(to_json(s)).allocator.costs, "path");
  EXPECT_EQ(to_json(parse_scenario(minimal()))["allocator"]["costs"], "euclidean");
  j["allocator"]["costs"] = "manhattan";
  const std::string e = error_of(j);
  EXPECT_NE(e.find("allocator.costs: 'manhattan' is not a cost; use euclidean or path"),
            std::string::npos)
      << e;
  j["allocator"]["costs"] = 3;
  EXPECT_NE(error_of(j).find("allocator.costs"), std::string::npos) << error_of(j);
}

TEST(ScenarioJson, PlannerAutoIsAccepted) {
  json j = minimal();
  j["planner"] = "auto";
  const Scenario s = parse_scenario(j);
  EXPECT_EQ(s.planner, "auto");
  EXPECT_NO_THROW(check_against(s, test_catalog()));
  j["planner"] = "Auto";
  EXPECT_NE(error_of(j).find("planner: unknown planner 'Auto'"), std::string::npos);
}

TEST(ScenarioJson, AllocatorMayBeAPlainName) {
  json j = minimal();
  j["allocator"] = "optimal";
  EXPECT_EQ(parse_scenario(j).allocator.name, "optimal");
}

TEST(ScenarioJson, MissingFieldIsNamed) {
  json j = minimal();
  j.erase("targets");
  EXPECT_NE(error_of(j).find("targets: missing field"), std::string::npos) << error_of(j);
  j = minimal();
  j["robots"][1].erase("col");
  EXPECT_NE(error_of(j).find("robots[1].col: missing field"), std::string::npos) << error_of(j);
}

TEST(ScenarioJson, UnknownAllocatorIsNamed) {
  json j = minimal();
  j["allocator"] = {{"name", "telepathy"}};
  const std::string e = error_of(j);
  EXPECT_NE(e.find("allocator.name"), std::string::npos) << e;
  EXPECT_NE(e.find("telepathy"), std::string::npos) << e;
  EXPECT_NE(e.find("column-decided"), std::string::npos) << e;  // lists the known ones
}

TEST(ScenarioJson, UnknownPlannerAndArenaAreNamed) {
  json j = minimal();
  j["planner"] = "teleport";
  EXPECT_NE(error_of(j).find("planner: unknown planner 'teleport'"), std::string::npos);
  j = minimal();
  j["arena"] = "moon";
  EXPECT_NE(error_of(j).find("arena: unknown arena 'moon'"), std::string::npos);
}

TEST(ScenarioJson, TargetOutsideTheMapIsNamed) {
  json j = minimal();
  j["targets"][1]["row"] = 10;  // rows 0..9
  const std::string e = error_of(j);
  EXPECT_NE(e.find("targets[1].row"), std::string::npos) << e;
  EXPECT_NE(e.find("outside the map"), std::string::npos) << e;
  j = minimal();
  j["targets"][0]["col"] = 8;  // cols 0..7
  EXPECT_NE(error_of(j).find("targets[0].col"), std::string::npos);
  j = minimal();
  j["robots"][0]["row"] = -1;
  EXPECT_NE(error_of(j).find("robots[0].row"), std::string::npos);
}

TEST(ScenarioJson, TwoRobotsInOneCellAreNamed) {
  json j = minimal();
  j["robots"][1] = {{"row", 9}, {"col", 0}};
  const std::string e = error_of(j);
  EXPECT_NE(e.find("robots[1]: two robots in one cell"), std::string::npos) << e;
  j = minimal();
  j["targets"][1] = j["targets"][0];
  EXPECT_NE(error_of(j).find("targets[1]: two targets in one cell"), std::string::npos);
}

TEST(ScenarioJson, BadClockRtfAndLossAreNamed) {
  json j = minimal();
  j["clock"] = {{"mode", "sometimes"}};
  EXPECT_NE(error_of(j).find("clock.mode"), std::string::npos);
  j["clock"] = {{"mode", "realtime"}, {"rtf", 0}};
  EXPECT_NE(error_of(j).find("clock.rtf"), std::string::npos);
  j["clock"] = {{"mode", "realtime"}, {"rtf", -3}};
  EXPECT_NE(error_of(j).find("clock.rtf"), std::string::npos);
  j["clock"] = {{"rtf", "fast"}};
  EXPECT_NE(error_of(j).find("clock.rtf: expected a number"), std::string::npos);
  j = minimal();
  j["network"] = {{"loss", 1.0}};
  EXPECT_NE(error_of(j).find("network.loss"), std::string::npos);
  j["network"] = {{"loss", -0.1}};
  EXPECT_NE(error_of(j).find("network.loss"), std::string::npos);
}

TEST(ScenarioJson, BadNetworkFieldsAreNamed) {
  json j = minimal();
  j["network"] = {{"udp_port", 70000}};
  EXPECT_NE(error_of(j).find("network.udp_port"), std::string::npos);
  j["network"] = {{"host_address", "127.0.0"}};
  EXPECT_NE(error_of(j).find("network.host_address"), std::string::npos);
  j["network"] = {{"robot_base", "127.0.0.254"}};  // robot 1 would be .255
  EXPECT_NE(error_of(j).find("network.robot_base"), std::string::npos);
  j["network"] = {{"host_address", "127.0.0.11"}};  // = robot 1
  EXPECT_NE(error_of(j).find("network.host_address"), std::string::npos);
}

TEST(ScenarioJson, WrongTypesAndUnknownFieldsAreNamed) {
  json j = minimal();
  j["seed"] = "one";
  EXPECT_NE(error_of(j).find("seed: expected a non-negative integer"), std::string::npos);
  j = minimal();
  j["seed"] = -4;
  EXPECT_NE(error_of(j).find("seed"), std::string::npos);
  j = minimal();
  j["robots"][0]["heading"] = "N";
  EXPECT_NE(error_of(j).find("robots[0].heading: unknown field"), std::string::npos);
  j = minimal();
  j["time_limt_s"] = 5;
  EXPECT_NE(error_of(j).find("time_limt_s: unknown field"), std::string::npos);
  j = minimal();
  j["robots"][0]["facing"] = "up";
  EXPECT_NE(error_of(j).find("robots[0].facing"), std::string::npos);
  j = minimal();
  j["robots"] = json::array();
  EXPECT_NE(error_of(j).find("robots: needs at least one robot"), std::string::npos);
  EXPECT_NE(error_of(json::array()).find("must be a JSON object"), std::string::npos);
  j = minimal();
  j["time_limit_s"] = 0;
  EXPECT_NE(error_of(j).find("time_limit_s"), std::string::npos);
  for (const double r : {0.0, -0.1, 10.5}) {
    j = minimal();
    j["reach_radius_m"] = r;
    EXPECT_NE(error_of(j).find("reach_radius_m: must be in (0, 10] metres"), std::string::npos)
        << r << ": " << error_of(j);
  }
  j = minimal();
  j["reach_radius_m"] = "close";
  EXPECT_NE(error_of(j).find("reach_radius_m"), std::string::npos);
}

TEST(DefaultScenario, IsTheFigure24Setup) {
  const Scenario s = default_scenario();
  EXPECT_EQ(s.arena, "thesis-10x8");
  EXPECT_EQ(s.robots.size(), 3u);
  EXPECT_EQ(s.targets.size(), 4u);
  EXPECT_EQ(s.allocator.name, "column-decided");
  EXPECT_EQ(s.allocator.costs, "euclidean");
  EXPECT_EQ(s.planner, "auto");  // thesis-grid on the thesis map (episode_test checks it ran)
  EXPECT_NO_THROW(check_scenario(s));
  EXPECT_NO_THROW(check_against(s, test_catalog()));
}

TEST(DefaultScenario, RandomPlacementIsSeededAndFree) {
  Scenario a = default_scenario();
  a.seed = 42;
  Scenario b = a;
  const maps::GridSpec grid;
  place_random_robots(&a, grid, 6);
  place_random_targets(&a, grid, 9);
  place_random_robots(&b, grid, 6);
  place_random_targets(&b, grid, 9);
  EXPECT_EQ(to_json(a), to_json(b));   // same seed, same cells
  EXPECT_NO_THROW(check_scenario(a));  // distinct robots, distinct targets
  for (const auto& r : a.robots) {
    for (const auto& t : a.targets) EXPECT_FALSE(r.cell == t) << "robot placed on a target";
  }
  Scenario c = default_scenario();
  c.seed = 43;
  place_random_robots(&c, grid, 6);
  EXPECT_NE(to_json(c)["robots"], to_json(a)["robots"]);
  EXPECT_THROW(place_random_robots(&c, grid, 80), std::invalid_argument);  // 80 cells, 4 targets
}

}  // namespace
}  // namespace garcia::episode
