// Tests of the episode commands of the arena binary (src/cli/run_command.cc, render_command.cc,
// sweep_command.cc, list_command.cc): exit codes, messages naming the field, the files written.
// Ports 22200-22299 (tests/port_blocks.cmake), distinct per TEST.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../episode/test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;
using testing::TempDir;

using testing::arena_binary;

// Writes `j` as a scenario file and runs `arena run` on it; returns the exit status.
int run_scenario(const TempDir& tmp, const json& j, std::string* out, int port) {
  const std::string file = tmp.file("scenario.json");
  std::ofstream(file) << j.dump(2);
  return testing::run_command("cd '" + tmp.str() + "' && '" + arena_binary() + "' --log-level warn run '" +
                                  file + "' --quiet --no-image --udp-port " + std::to_string(port) +
                                  " --tcp-port " + std::to_string(port + 1),
                              out);
}

json good() {
  return json::parse(R"({"robots": [{"row": 9, "col": 1}, {"row": 9, "col": 4}],
                         "targets": [{"row": 5, "col": 1}, {"row": 6, "col": 4}],
                         "time_limit_s": 60})");
}

// A route allocator in a one-shot episode (no mission: one target per robot, decided once):
// the run ends with an error saying what it needs, no robot moves and no result is written.
TEST(RunCommand, ARouteAllocatorInAOneShotRunSaysItNeedsAMission) {
  TempDir tmp("cli-routes-oneshot");
  std::string out;
  json j = good();
  j["allocator"] = "ssi-auction";
  EXPECT_EQ(run_scenario(tmp, j, &out, 22230), 1);
  EXPECT_NE(out.find("allocator 'ssi-auction' plans routes"), std::string::npos) << out;
  EXPECT_NE(out.find("needs a mission"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out/result.json")));
}

TEST(RunCommand, BrokenScenariosFailNamingTheField) {
  TempDir tmp("cli-broken");
  std::string out;
  json j = good();
  j.erase("targets");
  EXPECT_EQ(run_scenario(tmp, j, &out, 22200), 1);
  EXPECT_NE(out.find("targets: missing field"), std::string::npos) << out;

  j = good();
  j["allocator"] = "telepathy";
  EXPECT_EQ(run_scenario(tmp, j, &out, 22200), 1);
  EXPECT_NE(out.find("allocator.name: unknown allocator 'telepathy'"), std::string::npos) << out;

  j = good();
  j["targets"][1]["col"] = 8;
  EXPECT_EQ(run_scenario(tmp, j, &out, 22200), 1);
  EXPECT_NE(out.find("targets[1].col: 8 is outside the map"), std::string::npos) << out;

  j = good();
  j["robots"][1] = j["robots"][0];
  EXPECT_EQ(run_scenario(tmp, j, &out, 22200), 1);
  EXPECT_NE(out.find("robots[1]: two robots in one cell"), std::string::npos) << out;

  j = good();
  j["clock"] = {{"mode", "realtime"}, {"rtf", -1}};
  EXPECT_EQ(run_scenario(tmp, j, &out, 22200), 1);
  EXPECT_NE(out.find("clock.rtf"), std::string::npos) << out;

  std::ofstream(tmp.file("scenario.json")) << "{ not json";
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' run '" + tmp.file("scenario.json") + "'", &out),
            1);
  EXPECT_NE(out.find("is not valid JSON"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out/result.json")));
}

TEST(RunCommand, OverridesAndTimeLimitExitStatus) {
  TempDir tmp("cli-limit");
  std::string out;
  json j = good();
  j["time_limit_s"] = 1;
  EXPECT_EQ(run_scenario(tmp, j, &out, 22210), 3) << out;  // time limit
  EXPECT_NE(out.find("time_limit"), std::string::npos) << out;
  const json r = json::parse(testing::read_file(tmp.file("out/result.json")));
  EXPECT_EQ(r["outcome"], "time_limit");
  // --robots/--targets place at random free cells; --allocator and --seed override.
  const int rc = testing::run_command(
      "cd '" + tmp.str() + "' && '" + arena_binary() + "' --log-level warn run --quiet --no-image " +
          "--robots 2 --targets 3 --seed 5 --allocator hungarian --out o2 --udp-port 22212 " +
          "--tcp-port 22213",
      &out);
  EXPECT_EQ(rc, 0) << out;
  const json r2 = json::parse(testing::read_file(tmp.file("o2/result.json")));
  EXPECT_EQ(r2["scenario"]["allocator"]["name"], "hungarian");
  EXPECT_EQ(r2["scenario"]["seed"], 5);
  EXPECT_EQ(r2["scenario"]["robots"].size(), 2u);
  EXPECT_EQ(r2["scenario"]["targets"].size(), 3u);
  EXPECT_NEAR(r2["cost"]["gap_m"].get<double>(), 0.0, 1e-9);
}

// A robot driven into the inner wall of the obstacles arena: the run says not_reached (exit 7),
// names the robot and what stopped it, and shows reached 1 of 2.
TEST(RunCommand, ARobotThatDidNotReachItsTargetExitsSeven) {
  TempDir tmp("cli-not-reached");
  const json j = json::parse(R"({"arena": "obstacles", "allocator": "hungarian",
      "planner": "thesis-grid",
      "robots": [{"row": 1, "col": 6}, {"row": 7, "col": 0}],
      "targets": [{"row": 0, "col": 3}, {"row": 4, "col": 0}], "time_limit_s": 60})");
  std::string out;
  EXPECT_EQ(run_scenario(tmp, j, &out, 22250), 7) << out;
  EXPECT_NE(out.find("not_reached: 2 robots, 2 targets, reached 1 of 2"), std::string::npos) << out;
  EXPECT_NE(out.find("robot 0 (127.0.0.10): target 0 at (0, 3) not reached"), std::string::npos)
      << out;
  EXPECT_NE(out.find("blocked by inner_wall"), std::string::npos) << out;
  const json r = json::parse(testing::read_file(tmp.file("out/result.json")));
  EXPECT_EQ(r["outcome"], "not_reached");
  EXPECT_EQ(r["robots"][0]["reached"], false);
  EXPECT_EQ(r["robots"][0]["stopped_by"], "STALL");
  EXPECT_TRUE(r["robots"][0]["arrival_s"].is_null());
  EXPECT_EQ(r["robots"][1]["reached"], true);
  EXPECT_EQ(r["reached"], json({{"robots", 1}, {"of", 2}}));
}

TEST(RunCommand, ACellAnObstacleCoversIsRefused) {
  TempDir tmp("cli-covered");
  const json j = json::parse(R"({"arena": "obstacles",
      "robots": [{"row": 7, "col": 0}], "targets": [{"row": 2, "col": 2}]})");
  std::string out;
  EXPECT_EQ(run_scenario(tmp, j, &out, 22252), 1) << out;
  EXPECT_NE(out.find("targets[0]: cell (2, 2) is covered by obstacle 'box_a'"), std::string::npos)
      << out;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out/result.json")));
}

TEST(RunCommand, DefaultRunWritesTheOutputsAndRenderRedraws) {
  TempDir tmp("cli-default");
  std::string out;
  const int rc =
      testing::run_command("cd '" + tmp.str() + "' && '" + arena_binary() +
                               "' --log-level warn run --udp-port 22220 --tcp-port 22221",
                           &out);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("completed: 3 robots, 4 targets, reached 3 of 3, agreement yes, valid yes"),
            std::string::npos)
      << out;  // the one-line summary
  for (const char* f : {"result.json", "trajectories.csv", "messages.jsonl", "paths.png"}) {
    EXPECT_TRUE(std::filesystem::exists(tmp.file(std::string("out/") + f))) << f;
  }
  EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("out/result.json")), "");
  // messages.jsonl: one JSON object per line.
  std::ifstream tap(tmp.file("out/messages.jsonl"));
  std::string line;
  int lines = 0;
  while (std::getline(tap, line)) {
    EXPECT_TRUE(json::accept(line)) << line;
    ++lines;
  }
  EXPECT_GT(lines, 20);
  // render: redraw at another size, and a short frame sequence.
  std::filesystem::remove(tmp.file("out/paths.png"));
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' render '" + tmp.file("out") +
                                     "' --size 640x480 --frames --fps 0.5",
                                 &out),
            0)
      << out;
  EXPECT_TRUE(std::filesystem::exists(tmp.file("out/paths.png")));
  EXPECT_TRUE(std::filesystem::exists(tmp.file("out/frames/frame_00000.png"))) << out;
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' render '" + tmp.str() + "'", &out), 1);
  EXPECT_NE(out.find("result.json"), std::string::npos) << out;
  // The mission section's verdicts are drawn; a malformed one is refused naming the field.
  json result = json::parse(testing::read_file(tmp.file("out/result.json")));
  result["mission"]["targets"][0]["served_by"] = "r0";
  std::ofstream(tmp.file("out/result.json")) << result.dump();
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' render '" + tmp.file("out") + "'", &out), 1);
  EXPECT_NE(out.find("mission.targets[0].served_by must be a number or null, not a string"),
            std::string::npos)
      << out;
}

TEST(SweepCommand, WritesSummaryAndAggregate) {
  TempDir tmp("cli-sweep");
  const json spec = {{"base", good()},
                     {"allocators", {"column-decided", "greedy"}},
                     {"seeds", {1, 2}},
                     {"out", tmp.file("sw")},
                     {"base_port", 22240}};
  std::ofstream(tmp.file("spec.json")) << spec.dump(2);
  std::string out;
  const int rc = testing::run_command(
      "'" + arena_binary() + "' sweep '" + tmp.file("spec.json") + "' --quiet -j 2", &out);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("sweep: 4 episodes, 4 completed cleanly"), std::string::npos) << out;
  EXPECT_NE(out.find("greedy"), std::string::npos) << out;
  std::ifstream in(tmp.file("sw/summary.csv"));
  int lines = 0;
  std::string line;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 5);
  EXPECT_TRUE(std::filesystem::exists(tmp.file("sw/aggregate.csv")));
}

TEST(SweepCommand, AnEpisodeWithoutAnOutcomeFailsTheSweep) {
  // Killed by the wall-clock limit long before it can write result.json: the row says so and
  // the sweep's exit status counts it (it exited 0 before).
  TempDir tmp("cli-sweep-killed");
  const json spec = {{"base", good()}, {"out", tmp.file("sw")}, {"base_port", 22260}};
  std::ofstream(tmp.file("spec.json")) << spec.dump(2);
  std::string out;
  const int rc = testing::run_command(
      "'" + arena_binary() + "' sweep '" + tmp.file("spec.json") + "' --quiet --episode-wall-limit 0.001",
      &out);
  EXPECT_EQ(rc, 5) << out;
  EXPECT_NE(out.find("1 without an outcome"), std::string::npos) << out;
  EXPECT_NE(out.find("1 of 1 episodes did not run to an outcome"), std::string::npos) << out;
  EXPECT_NE(testing::read_file(tmp.file("sw/summary.csv")).find("killed after the wall-clock"),
            std::string::npos);
}

TEST(ListCommand, ListsArenasAllocatorsAndPlanners) {
  std::string out;
  ASSERT_EQ(testing::run_command("'" + arena_binary() + "' list", &out), 0) << out;
  for (const char* s : {"thesis-10x8", "column-decided", "hungarian", "thesis-grid", "direct"}) {
    EXPECT_NE(out.find(s), std::string::npos) << s;
  }
  ASSERT_EQ(testing::run_command("'" + arena_binary() + "' run --help", &out), 0);
  for (const char* s : {"--allocator", "--planner", "--seed", "--robots", "--targets", "--clock",
                        "--rtf", "--out", "--quiet", "--time-limit", "column-decided"}) {
    EXPECT_NE(out.find(s), std::string::npos) << s;
  }
}

}  // namespace
}  // namespace garcia::episode
