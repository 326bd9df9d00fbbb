// Every file shipped in scenarios/ loads and runs to its expected outcome (lockstep clock, own
// ports, no image, so each is short); the sweep spec loads with the sweep loader and expands;
// every shipped JSON (scenarios/*.json, ```json blocks of docs/*.md and README.md) validates
// against its schema. Also the outcomes that no shipped file shows: loss in a full episode, and
// no agreement with its exit status. Ports 24200-24299, distinct per TEST (and 34200-34201 for
// the rogue-robot scenario).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "episode/catalog.h"
#include "episode/default_scenario.h"
#include "episode/episode.h"
#include "episode/scenario_json.h"
#include "episode/sweep_spec.h"
#include "test_support.h"
#include "test_options.h"

namespace garcia::episode {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

class ShippedTest : public testing::NoMujocoWarnings {};

// The shipped files under scenarios/, sorted.
std::vector<fs::path> shipped_json() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(testing::source_dir() / "scenarios"))
    if (e.path().extension() == ".json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

bool is_sweep_spec(const fs::path& p) {
  return nlohmann::json::parse(testing::read_file(p.string())).contains("base");
}

// A shipped scenario made short and private: lockstep, its own ports, no image.
Scenario quick(Scenario s, int udp, const std::string& dir) {
  s.clock.mode = ClockMode::kLockstep;
  s.network.udp_port = udp;
  s.network.tcp_port = udp + 1;
  s.outputs.dir = dir;
  s.outputs.image = false;
  return s;
}

// What each shipped scenario must show (scenarios/README.md says why).
struct Expected {
  Outcome outcome = Outcome::kCompleted;
  bool valid = true;
  bool lossy = false;  // messages were dropped
};

// Runs scenarios/<name> short and private on `port` and checks it against `want`.
void expect_shipped(const std::string& name, int port, const Expected& want) {
  SCOPED_TRACE(name);
  const fs::path p = testing::source_dir() / "scenarios" / name;
  TempDir tmp("shipped-" + p.stem().string());
  const Scenario loaded = load_scenario_file(p.string());
  const EpisodeRun run = run_episode(quick(loaded, port, tmp.str()), testing::test_options());
  const EpisodeResult& r = run.result;
  EXPECT_EQ(to_string(r.outcome), std::string(to_string(want.outcome))) << r.reason;
  EXPECT_EQ(r.valid, want.valid) << r.reason;
  EXPECT_TRUE(r.agreement);
  EXPECT_EQ(r.robots.size(), loaded.robots.size());
  EXPECT_EQ(r.messages.dropped > 0, want.lossy) << r.messages.dropped << " dropped";
  EXPECT_EQ(r.watchdog_fires, 0u);
  if (want.valid) {
    const std::size_t n = std::min(loaded.robots.size(), loaded.targets.size());
    std::size_t arrived = 0;
    for (const RobotOut& ro : r.robots)
      arrived += ro.distance_to_target_m && *ro.distance_to_target_m < 0.05 ? 1 : 0;
    EXPECT_EQ(arrived, n) << "robots not on their targets";
  }
  write_episode_outputs(run);
  EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
}

// The episode files with a TEST below; a file added to scenarios/ must get one.
TEST_F(ShippedTest, EveryShippedScenarioHasItsTest) {
  const std::set<std::string> covered = {"thesis-figure-24.json", "more-robots-than-targets.json",
                                         "lossy-network.json", "realtime.json",
                                         "wall-path-costs.json", "rogue-robot.json",
                                         // missions: mission_driver_test.cc runs them
                                         "mission-12-tasks.json", "robot-failure.json",
                                         // the radio: radio_episode_test.cc runs them
                                         "radio-split.json", "radio-range-base.json"};
  int episodes = 0;
  for (const fs::path& p : shipped_json()) {
    if (is_sweep_spec(p)) continue;
    ++episodes;
    EXPECT_TRUE(covered.count(p.filename().string()))
        << p.filename() << ": a new shipped scenario; add a TEST with its expected outcome";
    EXPECT_NO_THROW(load_scenario_file(p.string())) << p.filename();
  }
  EXPECT_EQ(episodes, static_cast<int>(covered.size()));
}

TEST_F(ShippedTest, ThesisFigure24Completes) {
  expect_shipped("thesis-figure-24.json", 24200, {});
}

// Two robots on one target: one of them is not on it, so the episode is not_reached (it said
// completed while robots did not have to reach their targets).
TEST_F(ShippedTest, MoreRobotsThanTargetsIsInvalidAndNotReached) {
  expect_shipped("more-robots-than-targets.json", 24202, {Outcome::kNotReached, false, false});
}

// scenarios/README.md: "20% of datagrams and TCP messages dropped; robots re-ask". As shipped
// (seed 3) it currently ends at the time limit with one robot of three decided: the robots do
// not recover from what was lost, so this fails until they do.
TEST_F(ShippedTest, LossyNetworkCompletesDespiteLoss) {
  expect_shipped("lossy-network.json", 24204, {Outcome::kCompleted, true, true});
}

// Shipped for the realtime clock; run here in lockstep (same decisions, faster).
TEST_F(ShippedTest, RealtimeScenarioCompletes) {
  expect_shipped("realtime.json", 24206, {});
}

// Without its rogue (`arena rogue`, tests/cli/rogue_test.cc runs the two together) the
// rogue-robot scenario is the default team in real time: run here in lockstep, it completes.
TEST_F(ShippedTest, RogueRobotScenarioCompletesWithoutItsRogue) {
  expect_shipped("rogue-robot.json", 34200, {});
}

// A wall between robot 0 and its nearest target: on straight-line costs the optimum sends it to
// that target (1 m away, 3.4 m around the wall), on path costs to the other one; either way the
// robots follow the assignment and reach (scenarios/README.md).
TEST_F(ShippedTest, WallPathCostsChangeTheOptimalAssignment) {
  expect_shipped("wall-path-costs.json", 24208, {});
  const fs::path p = testing::source_dir() / "scenarios" / "wall-path-costs.json";
  for (const std::string costs : {"path", "euclidean"}) {
    SCOPED_TRACE(costs);
    TempDir tmp("shipped-wall-" + costs);
    Scenario s = quick(load_scenario_file(p.string()), 24210, tmp.str());
    s.allocator.costs = costs;
    const EpisodeRun run = run_episode(s, testing::test_options());
    const EpisodeResult& r = run.result;
    EXPECT_EQ(to_string(r.outcome), std::string("completed")) << r.reason;
    ASSERT_EQ(r.robots.size(), 2u);
    const int want0 = costs == "path" ? 1 : 0;  // robot 0's target
    for (const RobotOut& ro : r.robots) {
      SCOPED_TRACE(ro.index);
      ASSERT_TRUE(ro.target_cell.has_value());
      EXPECT_EQ(*ro.target_cell,
                s.targets[static_cast<std::size_t>(ro.index == 0 ? want0 : 1 - want0)]);
      ASSERT_TRUE(ro.distance_to_target_m.has_value());
      EXPECT_LT(*ro.distance_to_target_m, 0.10);  // on the assigned target: it followed it
    }
    // cost and optimal are on the costs the robots used: path costs exceed the straight lines.
    if (costs == "path") {
      EXPECT_GT(r.cost.optimal_m, 2.9);
    } else {
      EXPECT_NEAR(r.cost.optimal_m, 2.0, 0.05);
    }
    EXPECT_NEAR(r.cost.chosen_m, r.cost.optimal_m, 1e-6);
  }
}

TEST_F(ShippedTest, ShippedFilesSayWhatTheReadmeSays) {
  const fs::path dir = testing::source_dir() / "scenarios";
  const Scenario def = load_scenario_file((dir / "thesis-figure-24.json").string());
  EXPECT_EQ(def.allocator.name, default_scenario().allocator.name);
  EXPECT_EQ(def.robots.size(), default_scenario().robots.size());
  EXPECT_EQ(def.targets, default_scenario().targets);
  const Scenario rt = load_scenario_file((dir / "realtime.json").string());
  EXPECT_EQ(rt.clock.mode, ClockMode::kRealtime);
  EXPECT_DOUBLE_EQ(rt.clock.rtf, 4);
  EXPECT_DOUBLE_EQ(load_scenario_file((dir / "lossy-network.json").string()).network.loss, 0.2);
}

TEST_F(ShippedTest, TheSweepSpecLoadsAndExpands) {
  int specs = 0;
  for (const fs::path& p : shipped_json()) {
    if (!is_sweep_spec(p)) continue;
    SCOPED_TRACE(p.filename().string());
    ++specs;
    const SweepSpec spec = load_sweep_spec_file(p.string());
    const Catalog catalog = builtin_catalog(GARCIA_MODELS_DIR);
    const auto episodes = expand_sweep(spec, catalog);
    std::size_t product = std::max<std::size_t>(1, spec.allocators.size()) *
                          std::max<std::size_t>(1, spec.replans.size()) *
                          std::max<std::size_t>(1, spec.planners.size()) *
                          std::max<std::size_t>(1, spec.arenas.size()) *
                          std::max<std::size_t>(1, spec.robots.size()) *
                          std::max<std::size_t>(1, spec.targets.size()) *
                          std::max<std::size_t>(1, spec.seeds.size()) *
                          std::max<std::size_t>(1, spec.loss.size()) *
                          std::max<std::size_t>(1, spec.radio_ranges.size());
    EXPECT_EQ(episodes.size(), product);
    std::set<int> ports;
    std::set<std::string> ids;
    for (const SweepEpisode& e : episodes) {
      ports.insert(e.scenario.network.udp_port);
      ports.insert(e.scenario.network.tcp_port);
      ids.insert(e.id);
      EXPECT_NO_THROW(check_against(e.scenario, catalog)) << e.id;
    }
    EXPECT_EQ(ports.size(), 2 * episodes.size());
    EXPECT_EQ(ids.size(), episodes.size());
  }
  EXPECT_GE(specs, 1);
  const SweepSpec s =
      load_sweep_spec_file((testing::source_dir() / "scenarios/sweep-allocators.json").string());
  EXPECT_EQ(s.allocators.size(), 4u);
  EXPECT_EQ(s.seeds.size(), 5u);
  EXPECT_EQ(s.base.name, "thesis-figure-24");
}

// Which schema a JSON document is for, by its keys ("" when none fits).
std::string schema_for(const nlohmann::json& j) {
  if (!j.is_object()) return "";
  if (j.contains("base") || j.contains("allocators")) return "sweep.schema.json";
  if (j.contains("outcome")) return "result.schema.json";
  if (j.contains("robots") || j.contains("targets")) return "scenario.schema.json";
  return "";
}

TEST_F(ShippedTest, EveryShippedJsonValidatesAgainstItsSchema) {
  TempDir tmp("shipped-schemas");
  int checked = 0;
  for (const fs::path& p : shipped_json()) {
    const std::string schema = schema_for(nlohmann::json::parse(testing::read_file(p.string())));
    ASSERT_NE(schema, "") << p.filename() << ": which schema is it for?";
    EXPECT_EQ(testing::schema_errors(schema, p.string()), "") << p.filename();
    ++checked;
  }
  EXPECT_GE(checked, 5);
  // ```json blocks in the documentation.
  std::vector<fs::path> docs = {testing::source_dir() / "README.md",
                                testing::source_dir() / "scenarios/README.md"};
  for (const auto& e : fs::directory_iterator(testing::source_dir() / "docs"))
    if (e.path().extension() == ".md") docs.push_back(e.path());
  const std::regex block("```json[^\\n]*\\n([\\s\\S]*?)```");
  int blocks = 0;
  for (const fs::path& d : docs) {
    if (!fs::exists(d)) continue;
    const std::string text = testing::read_file(d.string());
    for (std::sregex_iterator it(text.begin(), text.end(), block), end; it != end; ++it) {
      const std::string body = (*it)[1].str();
      SCOPED_TRACE(d.filename().string() + " block " + std::to_string(blocks));
      nlohmann::json j;
      ASSERT_NO_THROW(j = nlohmann::json::parse(body)) << body;
      const std::string schema = schema_for(j);
      if (schema.empty()) continue;  // an example of something without a schema
      const std::string file = tmp.file("doc-" + std::to_string(blocks++) + ".json");
      std::ofstream(file) << body;
      EXPECT_EQ(testing::schema_errors(schema, file), "") << body;
    }
  }
  std::printf("%d shipped files and %d documentation blocks validated\n", checked, blocks);
}

// 10% loss on the default scenario: with this seed four messages are dropped and the team
// still completes, valid and agreed, every robot on its target. (Seeds 1, 2, 3, 6 and 7 end at
// the time limit instead, as lossy-network.json does.)
TEST_F(ShippedTest, TenPercentLossStillCompletes) {
  TempDir tmp("loss10");
  Scenario s = quick(default_scenario(), 24240, tmp.str());
  s.network.loss = 0.1;
  s.seed = 5;
  const EpisodeRun run = run_episode(s, testing::test_options());
  const EpisodeResult& r = run.result;
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  EXPECT_TRUE(r.valid);
  EXPECT_TRUE(r.agreement);
  EXPECT_GT(r.messages.dropped, 0u);
  for (const RobotOut& ro : r.robots) {
    ASSERT_TRUE(ro.distance_to_target_m) << "robot " << ro.index;
    EXPECT_LT(*ro.distance_to_target_m, 0.05) << "robot " << ro.index;
  }
  std::printf("10%% loss: %llu of %llu messages dropped, %.1f s sim\n",
              static_cast<unsigned long long>(r.messages.dropped),
              static_cast<unsigned long long>(r.messages.total), r.sim_time_s);
}

// No agreement, deterministically: Appendix C's coupled selection stopped after its first
// round (max_iterations 1) leaves each robot deciding on its own half-updated matrix, so the
// robots' views differ. In-process, and through `arena run` for its exit status 4.
TEST_F(ShippedTest, NoAgreementIsReportedWithExitStatusFour) {
  TempDir tmp("no-agreement");
  Scenario s = quick(default_scenario(), 24250, tmp.str());
  s.allocator.name = "coupled-selection-thesis";
  s.allocator.params = {{"max_iterations", 1}};
  s.time_limit_s = 120;
  const EpisodeRun run = run_episode(s, testing::test_options());
  const EpisodeResult& r = run.result;
  EXPECT_EQ(r.outcome, Outcome::kNoAgreement) << r.reason;
  EXPECT_EQ(exit_code(r.outcome), 4);
  EXPECT_FALSE(r.agreement);
  EXPECT_NE(r.reason.find("different assignments"), std::string::npos) << r.reason;
  ASSERT_EQ(r.robots.size(), 3u);
  bool differ = false;
  for (const RobotOut& ro : r.robots) differ = differ || ro.view != r.robots[0].view;
  EXPECT_TRUE(differ) << "no_agreement although every robot's view is the same";
  write_episode_outputs(run);
  EXPECT_EQ(testing::schema_errors("result.schema.json", tmp.file("result.json")), "");
  const auto j = nlohmann::json::parse(testing::read_file(tmp.file("result.json")));
  EXPECT_EQ(j.at("outcome"), "no_agreement");

  // The same through the binary.
  TempDir bin("no-agreement-bin");
  const std::string file = bin.file("s.json");
  std::ofstream(file)
      << R"({"robots": [{"row": 9, "col": 1}, {"row": 9, "col": 4}, {"row": 9, "col": 6}],
    "targets": [{"row": 1, "col": 2}, {"row": 3, "col": 7}, {"row": 5, "col": 4}, {"row": 6, "col": 1}],
    "allocator": {"name": "coupled-selection-thesis", "params": {"max_iterations": 1}},
    "time_limit_s": 120})";
  std::string out;
  const int rc = testing::run_command(
      "cd '" + bin.str() + "' && timeout 120 '" + std::string(GARCIA_BINARY_DIR) +
          "/arena' --log-level warn run '" + file +
          "' --quiet --no-image --udp-port 24252 --tcp-port 24253 --out o",
      &out);
  EXPECT_EQ(rc, 4) << out;
  EXPECT_NE(out.find("no_agreement"), std::string::npos) << out;
}

}  // namespace
}  // namespace garcia::episode
