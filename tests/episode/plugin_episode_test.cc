// User allocators in whole episodes (real sockets, real MuJoCo, lockstep): a plugin named by
// the scenario, by `arena run --allocator-plugin` and by a sweep spec drives every robot; a
// plugin that answers nonsense ends each robot's round with a recorded failure (outcome
// no_decision, exit 6), never the process; so does one that crashes (its code runs in worker
// processes). A round (distributed) plugin plays its rounds over the wire like the built-in auction.
// Ports 22340-22359, addresses 127.0.9x.x.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "episode/catalog.h"
#include "episode/default_scenario.h"
#include "episode/episode.h"
#include "episode/overrides.h"
#include "episode/result_json.h"
#include "episode/scenario_json.h"
#include "episode/sweep_spec.h"
#include "test_support.h"
#include "test_options.h"

namespace garcia::episode {
namespace {

Scenario quick(int port, int block, const std::string& dir) {
  Scenario s = default_scenario();
  s.clock.mode = ClockMode::kLockstep;
  s.network.udp_port = port;
  s.network.tcp_port = port + 1;
  s.network.robot_base = "127.0." + std::to_string(block) + ".10";
  s.network.host_address = "127.0." + std::to_string(block) + ".2";
  s.outputs.dir = dir;
  s.outputs.image = false;
  return s;
}

TEST(PluginEpisode, TheExamplePluginDrivesEveryRobotToItsTarget) {
  testing::TempDir tmp("plugin-example");
  Scenario s = quick(22340, 91, tmp.str());
  s.allocator = {"nearest-first", nlohmann::json::object(), GARCIA_EXAMPLE_PLUGIN};
  const EpisodeRun run = run_episode(s, testing::test_options());
  const EpisodeResult& r = run.result;
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  EXPECT_TRUE(r.agreement);
  EXPECT_TRUE(r.valid);
  for (const RobotOut& ro : r.robots) {
    ASSERT_TRUE(ro.distance_to_target_m) << "robot " << ro.index;
    EXPECT_LT(*ro.distance_to_target_m, 0.05) << "robot " << ro.index;
    EXPECT_EQ(ro.decision_outcome, "arrived");
  }
  write_episode_outputs(run);
  std::ifstream f(tmp.file("result.json"));
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["scenario"]["allocator"]["name"], "nearest-first");
  EXPECT_EQ(j["scenario"]["allocator"]["plugin"], GARCIA_EXAMPLE_PLUGIN);
}

TEST(PluginEpisode, APluginThatAnswersOutOfRangeEndsEachRoundRecordedNotTheProcess) {
  testing::TempDir tmp("plugin-bad");
  Scenario s = quick(22342, 92, tmp.str());
  s.allocator = {"bad-output", nlohmann::json::object(), GARCIA_BAD_OUT_OF_RANGE_PLUGIN};
  s.time_limit_s = 60;
  const EpisodeResult r = run_episode(s, testing::test_options()).result;
  EXPECT_EQ(r.outcome, Outcome::kNoDecision) << r.reason;
  EXPECT_EQ(exit_code(r.outcome), 6);
  EXPECT_NE(r.reason.find("robot 0 (127.0.92.10): decision failed: "), std::string::npos)
      << r.reason;
  EXPECT_NE(r.reason.find("bad-output"), std::string::npos) << "names the plugin: " << r.reason;
  for (const RobotOut& ro : r.robots) {
    EXPECT_EQ(ro.decision_outcome, "failed");
    EXPECT_TRUE(ro.behaviours.empty()) << "a failed round moves nothing";
  }
  // Nobody decided: agreement and validity are not known, and nothing claims them.
  EXPECT_FALSE(r.decided);
  const nlohmann::json j = to_json(r);
  EXPECT_TRUE(j.at("agreement").is_null()) << j.at("agreement");
  EXPECT_TRUE(j.at("valid").is_null()) << j.at("valid");
  EXPECT_NE(one_line_summary(r).find("agreement n/a, valid n/a"), std::string::npos)
      << one_line_summary(r);
}

TEST(PluginEpisode, TheRoundPluginBidsOverTheWireAndDrivesEveryRobotToItsTarget) {
  testing::TempDir tmp("plugin-round");
  Scenario s = quick(22352, 95, tmp.str());
  s.allocator = {"nearest-bid", nlohmann::json::object(), GARCIA_EXAMPLE_ROUND_PLUGIN};
  const EpisodeRun run = run_episode(s, testing::test_options());
  const EpisodeResult& r = run.result;
  ASSERT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  EXPECT_TRUE(r.agreement);
  EXPECT_TRUE(r.valid);
  EXPECT_GE(r.decision.iterations, 1) << "BID rounds were played";
  for (const RobotOut& ro : r.robots) {
    ASSERT_TRUE(ro.distance_to_target_m) << "robot " << ro.index;
    EXPECT_LT(*ro.distance_to_target_m, 0.05) << "robot " << ro.index;
    EXPECT_EQ(ro.decision_outcome, "arrived");
  }
}

// The team's episode process survives a plugin that dereferences NULL in advance(): every
// robot's round ends failed, result.json says no_decision with the plugin and the signal, and
// `arena run` exits with the documented code 6, not by a signal.
TEST(PluginEpisode, ACrashingPluginIsARecordedErrorAndExitSixNotASignal) {
  testing::TempDir tmp("plugin-crash");
  std::string out;
  const std::string arena = std::string(GARCIA_BINARY_DIR) + "/arena";
  const int rc = testing::run_command("'" + arena + "' run --quiet --no-image --udp-port 22354 " +
                                          "--tcp-port 22355 --time-limit 60 --allocator-plugin " +
                                          GARCIA_ROUND_CRASH_PLUGIN + " --out " + tmp.str(),
                                      &out);
  EXPECT_EQ(rc, 6) << out;
  std::ifstream f(tmp.file("result.json"));
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["outcome"], "no_decision");
  EXPECT_EQ(j["scenario"]["allocator"]["name"], "bad-round");
  const std::string reason = j["reason"];
  EXPECT_NE(reason.find("decision failed: "), std::string::npos) << reason;
  EXPECT_NE(reason.find("allocator plugin 'bad-round'"), std::string::npos) << reason;
  EXPECT_NE(reason.find("crashed (signal 11, SIGSEGV) in advance()"), std::string::npos) << reason;
  for (const auto& robot : j["robots"]) EXPECT_EQ(robot["decision_outcome"], "failed");
}

TEST(PluginEpisode, TheScenarioMustNameThePluginsAllocator) {
  Scenario s = quick(22344, 93, "unused");
  s.allocator = {"hungarian", nlohmann::json::object(), GARCIA_EXAMPLE_PLUGIN};
  try {
    check_against(s, builtin_catalog(GARCIA_MODELS_DIR));
    FAIL() << "a name the plugin does not export was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("allocator.name"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'nearest-first'"), std::string::npos) << e.what();
  }
  s.allocator.plugin = "/nonexistent/plugin.so";
  EXPECT_THROW(check_against(s, builtin_catalog(GARCIA_MODELS_DIR)), std::invalid_argument);
}

TEST(PluginEpisode, OverrideTakesThePluginsNameAndSweepsPutItOnTheAllocatorAxis) {
  ScenarioOverrides o;
  o.allocator_plugin = GARCIA_EXAMPLE_PLUGIN;
  const Catalog catalog = builtin_catalog(GARCIA_MODELS_DIR);
  const Scenario s = apply_overrides(quick(22346, 94, "unused"), o, catalog);
  EXPECT_EQ(s.allocator.name, "nearest-first");
  EXPECT_EQ(s.allocator.plugin, GARCIA_EXAMPLE_PLUGIN);

  const nlohmann::json spec = {{"allocators", {"hungarian"}},
                               {"allocator_plugins", {GARCIA_EXAMPLE_PLUGIN}},
                               {"seeds", {1, 2}},
                               {"out", "unused"}};
  const std::vector<SweepEpisode> eps = expand_sweep(parse_sweep_spec(spec, "."), catalog);
  ASSERT_EQ(eps.size(), 4u);
  int plugin_points = 0;
  for (const SweepEpisode& e : eps) {
    if (e.allocator == "nearest-first") {
      ++plugin_points;
      EXPECT_EQ(e.scenario.allocator.plugin, GARCIA_EXAMPLE_PLUGIN);
    } else {
      EXPECT_EQ(e.allocator, "hungarian");
      EXPECT_TRUE(e.scenario.allocator.plugin.empty());
    }
  }
  EXPECT_EQ(plugin_points, 2);
}

TEST(PluginEpisode, ArenaRunTakesAllocatorPlugin) {
  testing::TempDir tmp("plugin-cli");
  std::string out;
  const std::string arena = std::string(GARCIA_BINARY_DIR) + "/arena";
  int rc = testing::run_command("'" + arena + "' run --quiet --no-image --udp-port 22348 " +
                                    "--tcp-port 22349 --allocator-plugin " + GARCIA_EXAMPLE_PLUGIN +
                                    " --out " + tmp.str(),
                                &out);
  ASSERT_EQ(rc, 0) << out;
  std::ifstream f(tmp.file("result.json"));
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["scenario"]["allocator"]["name"], "nearest-first");
  EXPECT_EQ(j["outcome"], "completed");
  rc = testing::run_command("'" + arena + "' run --quiet --no-image --udp-port 22350 " +
                                "--tcp-port 22351 --time-limit 60 --allocator-plugin " +
                                GARCIA_BAD_OUT_OF_RANGE_PLUGIN + " --out " + tmp.str(),
                            &out);
  EXPECT_EQ(rc, 6) << out;
  EXPECT_NE(out.find("no_decision"), std::string::npos) << out;
}

}  // namespace
}  // namespace garcia::episode
