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
  const auto agg = aggregate(rows);
  ASSERT_EQ(agg.size(), 2u);
  EXPECT_EQ(agg[0].allocator, "column-decided");
  EXPECT_EQ(agg[0].episodes, 4);
  EXPECT_EQ(agg[1].failures, 0);
  EXPECT_NEAR(agg[1].mean_gap_m, 0.0, 1e-9);  // hungarian is the optimum
  EXPECT_GE(agg[0].mean_gap_m, -1e-9);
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

}  // namespace
}  // namespace garcia::episode
