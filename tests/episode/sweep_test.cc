// Tests of src/episode/sweep_spec.*, sweep_runner.* and sweep_summary.*: expansion into
// episodes with their own ports and loopback blocks, and a 2 x 2 x 2 sweep run as arena child
// processes writing 8 rows. Ports 22100-22199.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "episode/catalog.h"
#include "episode/scenario_json.h"
#include "episode/sweep_runner.h"
#include "episode/sweep_spec.h"
#include "episode/sweep_summary.h"
#include "physics/scene_builder.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;
using testing::TempDir;

json spec_2x2x2(const std::string& out) {
  return json{
      {"base",
       {{"robots", {{{"row", 9}, {"col", 1}}, {{"row", 9}, {"col", 4}}, {{"row", 9}, {"col", 6}}}},
        {"targets", {{{"row", 1}, {"col", 2}}, {{"row", 3}, {"col", 7}}, {{"row", 5}, {"col", 4}}}},
        {"time_limit_s", 120},
        {"outputs", {{"image", false}}}}},
      {"allocators", {"column-decided", "hungarian"}},
      {"robots", {2, 3}},
      {"seeds", {1, 2}},
      {"out", out},
      {"jobs", 2},
      {"base_port", 22100}};
}

TEST(SweepSpec, ExpandsTheProductWithOwnPortsAndAddresses) {
  const SweepSpec spec = parse_sweep_spec(spec_2x2x2("sw"), ".");
  const auto eps = expand_sweep(spec, builtin_catalog(default_models_dir()));
  ASSERT_EQ(eps.size(), 8u);
  std::set<int> ports;
  std::set<std::string> hosts, dirs;
  for (const auto& e : eps) {
    ports.insert(e.scenario.network.udp_port);
    ports.insert(e.scenario.network.tcp_port);
    hosts.insert(e.scenario.network.host_address);
    dirs.insert(e.scenario.outputs.dir);
    EXPECT_EQ(static_cast<int>(e.scenario.robots.size()), e.robots);
    EXPECT_EQ(e.scenario.allocator.name, e.allocator);
    EXPECT_EQ(e.scenario.seed, e.seed);
  }
  EXPECT_EQ(ports.size(), 16u);  // every episode its own UDP and TCP port
  EXPECT_EQ(hosts.size(), 8u);   // and its own loopback block
  EXPECT_EQ(dirs.size(), 8u);
  EXPECT_EQ(eps[0].allocator, "column-decided");  // product order: allocator slowest
  EXPECT_EQ(eps[7].allocator, "hungarian");
  EXPECT_EQ(eps[0].seed, 1u);  // seed fastest (no loss axis)
  EXPECT_EQ(eps[1].seed, 2u);
  // Same seed and count: same random cells; another seed: others.
  EXPECT_EQ(to_json(eps[0].scenario)["robots"], to_json(eps[4].scenario)["robots"]);
  EXPECT_NE(to_json(eps[0].scenario)["robots"], to_json(eps[1].scenario)["robots"]);
}

TEST(SweepSpec, PlannerAndArenaAxesNameTheirEpisodes) {
  json j = spec_2x2x2("sw");
  j.erase("allocators");
  j["robots"] = {3};
  j["seeds"] = {1};
  j["planners"] = {"thesis-grid", "direct"};
  j["arenas"] = {"thesis-10x8", "obstacles"};
  const auto eps = expand_sweep(parse_sweep_spec(j, "."), builtin_catalog(default_models_dir()));
  ASSERT_EQ(eps.size(), 4u);  // planner slower than arena
  EXPECT_EQ(eps[0].id, "0000-column-decided-thesis-grid-thesis-10x8-r3-t3-s1-l0");
  EXPECT_EQ(eps[1].id, "0001-column-decided-thesis-grid-obstacles-r3-t3-s1-l0");
  EXPECT_EQ(eps[2].planner, "direct");
  EXPECT_EQ(eps[3].arena, "obstacles");
  j["planners"] = {"auto"};  // resolved per arena, as the episode will
  const auto autos = expand_sweep(parse_sweep_spec(j, "."), builtin_catalog(default_models_dir()));
  ASSERT_EQ(autos.size(), 2u);
  EXPECT_EQ(autos[0].planner, "thesis-grid");
  EXPECT_EQ(autos[1].planner, "astar");
  for (const auto& e : eps) {
    EXPECT_EQ(e.scenario.planner, e.planner);  // named planners stay as named
    EXPECT_EQ(e.scenario.arena, e.arena);
    EXPECT_EQ(e.scenario.robots.size(), 3u);
  }
  j["targets"] = "robots";  // one target per robot, whatever the count
  j["robots"] = {2, 4};
  const auto same = expand_sweep(parse_sweep_spec(j, "."), builtin_catalog(default_models_dir()));
  ASSERT_EQ(same.size(), 4u);  // auto x 2 arenas x 2 robot counts
  for (const auto& e : same) {
    EXPECT_EQ(e.targets, e.robots) << e.id;
    EXPECT_EQ(e.scenario.targets.size(), e.scenario.robots.size()) << e.id;
  }
  j["targets"] = "lots";
  try {
    parse_sweep_spec(j, ".");
    ADD_FAILURE() << "targets \"lots\" was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("targets: expected a list of counts or \"robots\""),
              std::string::npos)
        << e.what();
  }
  j["targets"] = {3};
  j["robots"] = {3};
  // Same seed, another arena: the cells come from that arena's free cells.
  EXPECT_EQ(to_json(eps[1].scenario)["robots"], to_json(eps[3].scenario)["robots"]);
  j["arenas"] = {"thesis-10x8", "atlantis"};
  try {
    expand_sweep(parse_sweep_spec(j, "."), builtin_catalog(default_models_dir()));
    ADD_FAILURE() << "an unknown arena was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("atlantis"), std::string::npos) << e.what();
  }
}

TEST(SweepSpec, ReplanAxisSetsTheMissionPolicyAndNamesTheEpisodes) {
  json j = spec_2x2x2("sw");
  j["allocators"] = {"hungarian"};
  j["robots"] = {3};
  j["seeds"] = {1, 2};
  j["replans"] = {"on-idle", "on-change"};
  const auto eps = expand_sweep(parse_sweep_spec(j, "."), builtin_catalog(default_models_dir()));
  ASSERT_EQ(eps.size(), 4u);  // replan slower than seed
  EXPECT_EQ(eps[0].id, "0000-hungarian-on-idle-r3-t3-s1-l0");
  EXPECT_EQ(eps[3].id, "0003-hungarian-on-change-r3-t3-s2-l0");
  EXPECT_EQ(eps[1].replan, "on-idle");
  EXPECT_EQ(eps[2].replan, "on-change");
  EXPECT_EQ(eps[0].scenario.mission.replan, Replan::kOnIdle);
  EXPECT_EQ(eps[2].scenario.mission.replan, Replan::kOnChange);
  j.erase("replans");  // not swept: the base's policy, and the id does not name it
  const auto base = expand_sweep(parse_sweep_spec(j, "."), builtin_catalog(default_models_dir()));
  EXPECT_EQ(base[0].replan, "none");
  EXPECT_EQ(base[0].id, "0000-hungarian-r3-t3-s1-l0");
  j["replans"] = {"on-idle", "whenever"};
  try {
    parse_sweep_spec(j, ".");
    ADD_FAILURE() << "replan 'whenever' was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("replans[1]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("on-change"), std::string::npos) << e.what();
  }
}

TEST(SweepSpec, RadioRangesAndVfcAllocatorsSetTheRadio) {
  json j = spec_2x2x2("sw");
  j["allocators"] = {"column-decided", "column-decided+vfc"};
  j["robots"] = {3};
  j["seeds"] = {1};
  j["radio_ranges"] = {1.5, 4};
  const auto eps =
      expand_sweep(parse_sweep_spec(j, "."), builtin_catalog(default_models_dir()));
  ASSERT_EQ(eps.size(), 4u);  // allocator slowest, the range fastest
  EXPECT_EQ(eps[0].allocator, "column-decided");
  EXPECT_EQ(eps[3].allocator, "column-decided+vfc");
  EXPECT_EQ(eps[3].scenario.allocator.name, "column-decided") << "+vfc is not part of the name";
  EXPECT_FALSE(eps[0].scenario.radio.vfc);
  EXPECT_TRUE(eps[3].scenario.radio.vfc);
  EXPECT_EQ(eps[0].radio_range, 1.5);
  EXPECT_EQ(eps[1].radio_range, 4);
  // The base's radio is perfect: a range makes it a disc of that range.
  EXPECT_EQ(eps[1].scenario.radio.model, "disc");
  EXPECT_EQ(eps[1].scenario.radio.config.range_m, 4);
  EXPECT_EQ(eps[1].scenario.radio.config.model, net::RadioModel::kDisc);
  EXPECT_NE(eps[0].id.find("-rr1.5"), std::string::npos) << eps[0].id;
  EXPECT_NE(eps[2].id.find("column-decided+vfc"), std::string::npos) << eps[2].id;
  // Without the axis the base's radio stays and the id says nothing of it.
  const auto plain =
      expand_sweep(parse_sweep_spec(spec_2x2x2("sw"), "."), builtin_catalog(default_models_dir()));
  EXPECT_EQ(plain[0].radio_range, 0);
  EXPECT_EQ(plain[0].scenario.radio.model, "perfect");
  EXPECT_EQ(plain[0].id.find("-rr"), std::string::npos);
}

TEST(SweepSpec, BadSpecsNameTheField) {
  auto error_of = [](const json& j) -> std::string {
    try {
      expand_sweep(parse_sweep_spec(j, "."), builtin_catalog(default_models_dir()));
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  json j = spec_2x2x2("x");
  j["allocators"] = {"column-decided", "psychic"};
  EXPECT_NE(error_of(j).find("allocator.name: unknown allocator 'psychic'"), std::string::npos)
      << error_of(j);
  j = spec_2x2x2("x");
  j["robots"] = {2, 0};
  EXPECT_NE(error_of(j).find("robots[1]"), std::string::npos);
  j = spec_2x2x2("x");
  j["loss"] = {0.5, 1.5};
  EXPECT_NE(error_of(j).find("loss[1]"), std::string::npos);
  j = spec_2x2x2("x");
  j["seed"] = {1};
  EXPECT_NE(error_of(j).find("seed: unknown field"), std::string::npos);
  j = spec_2x2x2("x");
  j["planners"] = {"thesis-grid", "teleport"};
  EXPECT_NE(error_of(j).find("teleport"), std::string::npos) << error_of(j);
  j = spec_2x2x2("x");
  j["arenas"] = json::array();
  EXPECT_NE(error_of(j).find("arenas: must not be empty"), std::string::npos) << error_of(j);
  j = spec_2x2x2("x");
  j["allocators"] = {"column-decided+relay"};
  EXPECT_NE(error_of(j).find("only vfc"), std::string::npos) << error_of(j);
  j = spec_2x2x2("x");
  j["radio_ranges"] = {3, 0};
  EXPECT_NE(error_of(j).find("radio_ranges[1]"), std::string::npos) << error_of(j);
  j = spec_2x2x2("x");
  j["seeds"] = {{"from", 3}};
  EXPECT_NE(error_of(j).find("seeds.count: missing field"), std::string::npos);
}

TEST(SweepRunner, TwoByTwoByTwoSweepWritesEightRows) {
  TempDir tmp("sweep");
  const SweepSpec spec = parse_sweep_spec(spec_2x2x2(tmp.file("sw")), ".");
  const auto eps = expand_sweep(spec, builtin_catalog(default_models_dir()));
  SweepRunOptions o;
  o.arena_exe = std::string(GARCIA_BINARY_DIR) + "/arena";
  o.jobs = 2;
  o.episode_wall_limit_s = 240;
  o.extra_args = {"--log-level", "warn"};
  std::size_t progress_calls = 0;
  const auto rows = run_sweep(eps, o, [&](const std::vector<SweepRow>& done, std::size_t total) {
    ++progress_calls;
    EXPECT_EQ(total, 8u);
    EXPECT_EQ(done.size(), progress_calls);
  });
  ASSERT_EQ(rows.size(), 8u);
  EXPECT_EQ(progress_calls, 8u);
  for (const SweepRow& r : rows) {
    EXPECT_EQ(r.exit_code, 0) << r.episode.id << ": " << r.reason;
    ASSERT_TRUE(r.result.is_object()) << r.episode.id;
    EXPECT_EQ(r.result["outcome"], "completed") << r.episode.id;
    EXPECT_TRUE(r.result["valid"].get<bool>());  // robots <= targets: both allocators valid
  }
  const std::string summary = tmp.file("summary.csv");
  write_summary_csv(rows, summary);
  std::ifstream in(summary);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 1 + 8);  // header + one row per episode
  // One group per allocator x robot count (the varied axes); the two seeds are replicates.
  const auto agg = aggregate(rows);
  ASSERT_EQ(agg.size(), 4u);
  EXPECT_EQ(agg[0].allocator, "column-decided");
  EXPECT_EQ(agg[0].robots, 2);
  EXPECT_EQ(agg[1].robots, 3);
  for (const GroupAggregate& a : agg) {
    EXPECT_EQ(a.episodes, 2);
    EXPECT_EQ(a.completed, 2);
    EXPECT_EQ(a.failures, 0);
    EXPECT_EQ(a.gap_m.n, 2);
    EXPECT_EQ(a.path_m.n, 2);
    EXPECT_GT(a.path_m.mean, 0.5);  // every robot drove to its target
    EXPECT_EQ(a.reach_s.n, 2);
    EXPECT_GE(a.gap_m.mean, -1e-9);
  }
  EXPECT_NEAR(agg[2].gap_m.mean, 0.0, 1e-9);  // hungarian is the optimum
  EXPECT_NEAR(agg[3].gap_m.mean, 0.0, 1e-9);
}

TEST(SweepRunner, AFailedEpisodeIsARowWithItsReason) {
  TempDir tmp("sweep-fail");
  json j = spec_2x2x2(tmp.file("sw"));
  j.erase("allocators");
  j.erase("robots");
  j["seeds"] = {1};
  j["base_port"] = 22150;
  j["base"]["time_limit_s"] = 2;  // too short: every robot needs longer
  const auto eps = expand_sweep(parse_sweep_spec(j, "."), builtin_catalog(default_models_dir()));
  ASSERT_EQ(eps.size(), 1u);
  SweepRunOptions o;
  o.arena_exe = std::string(GARCIA_BINARY_DIR) + "/arena";
  const auto rows = run_sweep(eps, o, {});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].exit_code, 3);
  EXPECT_NE(rows[0].reason.find("time limit"), std::string::npos) << rows[0].reason;
  write_summary_csv(rows, tmp.file("summary.csv"));
  const std::string csv = testing::read_file(tmp.file("summary.csv"));
  EXPECT_NE(csv.find("time_limit"), std::string::npos) << csv;
}

// Rows made by hand: a completed one, a not_reached one, one where nobody decided (agreement
// and valid null) and one killed by a signal without a result.
std::vector<SweepRow> four_kinds_of_row() {
  std::vector<SweepRow> rows(4);
  for (SweepRow& r : rows) {
    r.episode.allocator = "greedy";
    r.episode.planner = "thesis-grid";
    r.episode.arena = "t8";
    r.episode.scenario.outputs.dir = "d";
  }
  rows[0].exit_code = 0;
  rows[0].result = {{"outcome", "completed"},
                    {"agreement", true},
                    {"valid", true},
                    {"reached", {{"robots", 3}, {"of", 3}}}};
  rows[1].exit_code = 7;
  rows[1].reason = "robot 1 (127.0.0.11): target 2 at (5, 4) not reached";
  rows[1].result = {{"outcome", "not_reached"},
                    {"agreement", true},
                    {"valid", false},
                    {"reached", {{"robots", 1}, {"of", 3}}}};
  rows[2].exit_code = 6;
  rows[2].reason = "robot 0 (127.0.0.10): decision failed: no vector";
  rows[2].result = {{"outcome", "no_decision"},
                    {"agreement", nullptr},
                    {"valid", nullptr},
                    {"reached", {{"robots", 0}, {"of", 0}}}};
  rows[3].exit_code = -1;
  rows[3].reason = "killed by signal 11 (Segmentation fault)";
  return rows;
}

TEST(SweepSummary, CountsReachedNotReachedAndCrashedRows) {
  const std::vector<SweepRow> rows = four_kinds_of_row();
  EXPECT_TRUE(ran_to_outcome(rows[0]));
  EXPECT_TRUE(ran_to_outcome(rows[1]));  // an outcome, if not a good one
  EXPECT_TRUE(ran_to_outcome(rows[2]));
  EXPECT_FALSE(ran_to_outcome(rows[3]));
  const auto agg = aggregate(rows);
  ASSERT_EQ(agg.size(), 1u);
  EXPECT_EQ(agg[0].episodes, 4);
  EXPECT_EQ(agg[0].completed, 1);
  EXPECT_EQ(agg[0].failures, 3);
  EXPECT_EQ(agg[0].not_reached, 1);
  EXPECT_EQ(agg[0].crashed, 1);
  EXPECT_EQ(agg[0].invalid, 1);  // the not_reached row's valid false; null is not counted
  EXPECT_EQ(agg[0].robots_reached, 4);
  EXPECT_EQ(agg[0].robots_with_target, 6);
  // Failures by outcome; the killed one has none of its own.
  EXPECT_EQ(agg[0].failures_text(), "crashed 1; no_decision 1; not_reached 1");
}

TEST(SweepSummary, CsvCarriesReachedCountsAndNaForUnknownAgreement) {
  TempDir tmp("sweep-summary");
  const std::vector<SweepRow> rows = four_kinds_of_row();
  write_summary_csv(rows, tmp.file("summary.csv"));
  std::istringstream csv(testing::read_file(tmp.file("summary.csv")));
  std::vector<std::string> lines;
  for (std::string l; std::getline(csv, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_NE(lines[0].find(",dir,reached,with_target"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find(",reached,with_target,planner,arena"), std::string::npos) << lines[0];
  // ... reached, with_target, planner, arena, robot_collisions, path_m, reach_s (the hand-made
  // results have no robots: no path, no reach time).
  EXPECT_NE(lines[1].find(",3,3,thesis-grid,t8,0,,"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find(",1,3,thesis-grid,t8,0,,"), std::string::npos) << lines[2];
  EXPECT_NE(lines[3].find(",n/a,n/a,"), std::string::npos) << lines[3];
  // ... then the mission totals (makespan_s .. messages_per_served), empty without a result.
  // ... then the replan policy (empty: the hand-made rows name none), and last the radio range
  // (empty: no radio_ranges axis).
  EXPECT_EQ(lines[4].substr(lines[4].size() - 30), ",,,thesis-grid,t8,,,,,,,,,,,,,") << lines[4];
  EXPECT_NE(lines[0].find(",reach_s,makespan_s,latency_mean_s,latency_max_s,wait_mean_s,"
                          "wasted_m,rounds,interruptions,messages_per_served,replan,radio_range"),
            std::string::npos)
      << lines[0];
  write_aggregate_csv(aggregate(rows), tmp.file("aggregate.csv"));
  const std::string agg = testing::read_file(tmp.file("aggregate.csv"));
  EXPECT_NE(agg.find("allocator,planner,arena,robots,targets,loss,episodes,completed,failures,"
                     "not_reached,failed,crashed,invalid,robots_reached,robots_with_target,reached_pct,"
                     "gap_m_n,gap_m_mean,gap_m_sd,gap_m_ci95,"),
            std::string::npos)
      << agg;
  // greedy, thesis-grid, t8, 0 robots, 0 targets, loss 0: 4 episodes, 1 completed, 3 failures,
  // 1 not_reached, 0 failed, 1 crashed, 1 invalid, 4 of 6 robots reached (66.7%).
  EXPECT_NE(agg.find("greedy,thesis-grid,t8,0,0,0,4,1,3,1,0,1,1,4,6,66.6667,"), std::string::npos)
      << agg;
  EXPECT_NE(agg.find(",failure_outcomes,replan,radio_range,agreement_pct,valid_pct\n"),
            std::string::npos)
      << agg;
  // Then the radio range (none), agreement % and valid % over the 3 rows with a result: the
  // completed and the not_reached one agreed (2 of 3), only the completed one was valid (1 of
  // 3); the undecided one (null) is neither.
  EXPECT_NE(agg.find(",crashed 1; no_decision 1; not_reached 1,,,66.6667,33.3333\n"),
            std::string::npos)
      << agg;
}

}  // namespace
}  // namespace garcia::episode
