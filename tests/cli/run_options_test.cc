// `arena run` options through the binary, as a new user types them (src/cli/run_command.cc,
// src/cli/main.cc): an option error exits 1 (the documented status for bad input) with a
// message naming the option; --seed -1 is refused rather than wrapped; --arena with --robots
// and --targets needs no scenario file; --quiet silences info lines; the progress line shows
// up even when stderr is not a terminal; an unknown scenario field lists every allowed one; an
// open-RxC arena is generated from its name. Ports 22380-22389 on loopback.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../episode/test_support.h"

namespace garcia::episode {
namespace {

using testing::arena_binary;

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(RunOptions, OptionErrorsExitOneAndNameTheOption) {
  std::string out;
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' run --seed -1", &out), 1) << out;
  EXPECT_TRUE(has(out, "--seed")) << out;
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' run --robots abc", &out), 1) << out;
  EXPECT_TRUE(has(out, "--robots")) << out;
  EXPECT_TRUE(has(out, "abc")) << out;
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' run --no-such-option 3", &out), 1) << out;
  EXPECT_TRUE(has(out, "--no-such-option")) << out;
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' run --help", &out), 0) << out;
  EXPECT_TRUE(has(out, "--arena")) << out;
}

TEST(RunOptions, ArenaRobotsAndTargetsNeedNoScenarioFileAndQuietIsQuiet) {
  testing::TempDir tmp("run-options-arena");
  std::string out;
  const int rc = testing::run_command(
      "'" + arena_binary() +
          "' run --arena open-40x40 --robots 4 --targets 5 --seed 3 --time-limit 900 --quiet "
          "--no-image --udp-port 22380 --tcp-port 22381 --out '" +
          tmp.str() + "'",
      &out);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_FALSE(has(out, "[info]")) << "--quiet lets no info line through: " << out;
  std::ifstream f(tmp.file("result.json"));
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["scenario"]["arena"], "open-40x40");
  EXPECT_EQ(j["scenario"]["robots"].size(), 4u);
  EXPECT_EQ(j["scenario"]["targets"].size(), 5u);
  EXPECT_EQ(j["outcome"], "completed");
}

TEST(RunOptions, ProgressShowsWhenStderrIsNotATerminal) {
  testing::TempDir tmp("run-options-progress");
  std::string out;  // stdout and stderr go to a pipe: not a terminal
  const int rc = testing::run_command("'" + arena_binary() +
                                          "' --log-level warn run --no-image --udp-port 22382 "
                                          "--tcp-port 22383 --out '" +
                                          tmp.str() + "'",
                                      &out);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_TRUE(has(out, "sim ")) << out;
  EXPECT_TRUE(has(out, " of 300 s")) << "the line shows the time limit: " << out;
}

TEST(RunOptions, AnUnknownScenarioFieldListsEveryAllowedField) {
  testing::TempDir tmp("run-options-field");
  {
    std::ofstream f(tmp.file("s.json"));
    f << R"({"robots": [{"row": 9, "col": 1}], "targets": [{"row": 1, "col": 2}], "colour": 1})";
  }
  std::string out;
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' run '" + tmp.file("s.json") + "'", &out), 1);
  EXPECT_TRUE(has(out, "colour")) << out;
  for (const char* field : {"allocator", "clock", "network", "outputs", "planner", "seed"}) {
    EXPECT_TRUE(has(out, field)) << field << " is not listed: " << out;
  }
}

TEST(RunOptions, AGeneratedArenaRunsFromItsNameAndABadSizeSaysTheLimit) {
  testing::TempDir tmp("run-options-generated");
  std::string out;
  const int rc = testing::run_command(
      "'" + arena_binary() +
          "' run --arena open-7x12 --robots 3 --targets 3 --seed 5 --quiet --no-image "
          "--udp-port 22384 --tcp-port 22385 --out '" +
          tmp.str() + "'",
      &out);
  ASSERT_EQ(rc, 0) << out;
  std::ifstream f(tmp.file("result.json"));
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["scenario"]["arena"], "open-7x12");
  EXPECT_EQ(j["scenario"]["name"], "open-7x12") << "named after its arena, not the default";
  for (const auto& t : j["scenario"]["targets"]) {
    EXPECT_LT(t["row"].get<int>(), 7);
    EXPECT_LT(t["col"].get<int>(), 12);
  }
  EXPECT_EQ(j["outcome"], "completed");
  EXPECT_EQ(
      testing::run_command("'" + arena_binary() + "' run --arena open-101x3 --robots 1 --targets 1", &out),
      1)
      << out;
  EXPECT_TRUE(has(out, "open-101x3")) << out;
  EXPECT_TRUE(has(out, "1..100")) << out;
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' list arenas", &out), 0) << out;
  EXPECT_TRUE(has(out, "open-RxC")) << out;
}

}  // namespace
}  // namespace garcia::episode
