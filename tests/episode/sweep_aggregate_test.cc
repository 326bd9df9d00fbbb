// Tests of src/episode/sweep_aggregate.*: groups by every axis but the seed, statistics with
// Student-t confidence intervals, robot-robot contacts told from robot-obstacle ones, and
// failed episodes counted in the means (not dropped).
#include "episode/sweep_aggregate.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;

TEST(SweepAggregate, DescribeGivesMeanSdAndStudentT95) {
  const Stat s = describe({1, 2, 3, 4});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.sd, 1.290994, 1e-6);
  EXPECT_NEAR(s.ci95, 3.182 * 1.290994 / 2, 1e-6);  // t(0.975, 3) = 3.182
  EXPECT_EQ(describe({}).n, 0);
  EXPECT_EQ(describe({7}).mean, 7);
  EXPECT_EQ(describe({7}).ci95, 0);  // one value: no interval
  // Many values: the normal quantile.
  std::vector<double> v(100);
  for (int i = 0; i < 100; ++i) v[i] = i % 2;
  const Stat big = describe(v);
  EXPECT_NEAR(big.ci95, 1.96 * big.sd / 10, 1e-9);
}

// An episode row of `planner` whose robots drove `path` metres each and arrived at `arrive`
// (negative: not reached), with the given contacts.
SweepRow row(const std::string& planner, std::uint64_t seed, const std::string& outcome,
             std::vector<std::pair<double, double>> robots, json collisions) {
  SweepRow r;
  r.episode.allocator = "hungarian";
  r.episode.planner = planner;
  r.episode.arena = "obstacles";
  r.episode.robots = static_cast<int>(robots.size());
  r.episode.targets = r.episode.robots;
  r.episode.seed = seed;
  r.exit_code = outcome == "completed" ? 0 : 7;
  json rs = json::array();
  int reached = 0;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const bool ok = robots[i].second >= 0;
    reached += ok;
    rs.push_back({{"target", static_cast<int>(i)},
                  {"path_length_m", robots[i].first},
                  {"reached", ok},
                  {"arrival_s", ok ? json(robots[i].second) : json()}});
  }
  r.result = {{"outcome", outcome},
              {"valid", true},
              {"cost", {{"gap_m", 0.0}, {"gap_ratio", 0.0}}},
              {"reached", {{"robots", reached}, {"of", robots.size()}}},
              {"robots", rs},
              {"collisions", collisions}};
  return r;
}

TEST(SweepAggregate, GroupsByPlannerAndCountsFailedEpisodesInTheMeans) {
  std::vector<SweepRow> rows;
  rows.push_back(row("astar", 1, "completed", {{2.0, 10}, {4.0, 20}}, json::array()));
  rows.push_back(row("direct", 1, "not_reached", {{1.0, -1}, {1.0, 8}},
                     json::array({{{"a", "r0"}, {"b", "box_a"}, {"time_s", 3.0}},
                                  {{"a", "r0"}, {"b", "r1"}, {"time_s", 4.0}}})));
  rows.push_back(row("astar", 2, "completed", {{3.0, 12}, {3.0, 16}}, json::array()));
  const auto agg = aggregate(rows);
  ASSERT_EQ(agg.size(), 2u);
  EXPECT_EQ(agg[0].planner, "astar");
  EXPECT_EQ(agg[0].episodes, 2);
  EXPECT_DOUBLE_EQ(agg[0].path_m.mean, 3.0);    // (3 + 3) / 2
  EXPECT_DOUBLE_EQ(agg[0].reach_s.mean, 14.5);  // (15 + 14) / 2
  EXPECT_DOUBLE_EQ(agg[0].reached_pct(), 100);
  EXPECT_EQ(agg[1].planner, "direct");
  EXPECT_EQ(agg[1].failures, 1);
  EXPECT_EQ(agg[1].not_reached, 1);
  EXPECT_DOUBLE_EQ(agg[1].reached_pct(), 50);
  // The failed episode is in the means: two contacts, one between robots.
  EXPECT_EQ(agg[1].collisions.n, 1);
  EXPECT_DOUBLE_EQ(agg[1].collisions.mean, 2);
  EXPECT_DOUBLE_EQ(agg[1].robot_collisions.mean, 1);
  EXPECT_DOUBLE_EQ(agg[1].reach_s.mean, 8);  // only the robot that reached
  const std::string table = format_aggregate_table(agg);
  EXPECT_NE(table.find("hungarian astar"), std::string::npos) << table;  // the varied axis
  EXPECT_EQ(table.find("obstacles"), std::string::npos) << table;        // not varied
}

TEST(SweepAggregate, CsvHasOneRowPerGroupWithEveryAxis) {
  testing::TempDir tmp("sweep-aggregate");
  std::vector<SweepRow> rows;
  rows.push_back(row("astar", 1, "completed", {{2.0, 10}}, json::array()));
  rows.push_back(row("astar", 2, "completed", {{4.0, 12}}, json::array()));
  write_aggregate_csv(aggregate(rows), tmp.file("aggregate.csv"));
  const std::string csv = testing::read_file(tmp.file("aggregate.csv"));
  EXPECT_NE(csv.find("\nhungarian,astar,obstacles,1,1,0,2,2,0,0,0,0,0,2,2,100,"), std::string::npos)
      << csv;
  // path_m: n 2, mean 3, sd sqrt(2), ci95 12.706 * sqrt(2) / sqrt(2).
  EXPECT_NE(csv.find(",2,3,1.41421,12.706,"), std::string::npos) << csv;
}

TEST(SweepAggregate, MissionTotalsAreDescribedOverTheRowsThatHaveThem) {
  std::vector<SweepRow> rows = {row("astar", 1, "completed", {{1, 5}}, json::array()),
                                row("astar", 2, "completed", {{1, 5}}, json::array()),
                                row("astar", 3, "time_limit", {{1, -1}}, json::array())};
  rows[0].result["mission"] = {{"makespan_s", 100.0},
                               {"latency_mean_s", 40.0},
                               {"robots", json::array({{{"wasted_m", 1.5}}, {{"wasted_m", 0.5}}})}};
  rows[1].result["mission"] = {{"makespan_s", 120.0},
                               {"latency_mean_s", 50.0},
                               {"robots", json::array({{{"wasted_m", 0.0}}})}};
  rows[2].result["mission"] = {{"makespan_s", nullptr},  // nothing served
                               {"latency_mean_s", nullptr},
                               {"robots", json::array({{{"wasted_m", 3.0}}})}};
  const std::vector<GroupAggregate> agg = aggregate(rows);
  ASSERT_EQ(agg.size(), 1u);
  EXPECT_EQ(agg[0].makespan_s.n, 2);
  EXPECT_DOUBLE_EQ(agg[0].makespan_s.mean, 110);
  EXPECT_DOUBLE_EQ(agg[0].latency_mean_s.mean, 45);
  EXPECT_EQ(agg[0].wasted_m.n, 3);  // the team's sum per episode, the unfinished one included
  EXPECT_DOUBLE_EQ(agg[0].wasted_m.mean, (2.0 + 0.0 + 3.0) / 3);
  testing::TempDir tmp("aggregate-mission");
  write_aggregate_csv(agg, tmp.file("aggregate.csv"));
  const std::string csv = testing::read_file(tmp.file("aggregate.csv"));
  EXPECT_NE(csv.find(",makespan_s_n,makespan_s_mean,makespan_s_sd,makespan_s_ci95,"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find(",wasted_m_n,wasted_m_mean,wasted_m_sd,wasted_m_ci95,failure_outcomes"),
            std::string::npos)
      << csv;
}

// Replan policies are an axis: one group each, named in the table, whose columns are the
// mission's totals (makespan, latency, wasted travel) rather than the last round's gap.
TEST(SweepAggregate, ReplanPoliciesGroupApartAndTheTableShowsMissionTotals) {
  std::vector<SweepRow> rows;
  for (const char* replan : {"on-idle", "on-change"}) {
    for (std::uint64_t seed : {1, 2}) {
      SweepRow r = row("astar", seed, "completed", {{1, 5}}, json::array());
      r.episode.replan = replan;
      const double makespan = std::string(replan) == "on-idle" ? 130.0 : 120.0;
      r.result["mission"] = {{"makespan_s", makespan + static_cast<double>(seed)},
                             {"latency_mean_s", 20.0},
                             {"robots", json::array({{{"wasted_m", 0.25}}})}};
      rows.push_back(r);
    }
  }
  const std::vector<GroupAggregate> agg = aggregate(rows);
  ASSERT_EQ(agg.size(), 2u);
  EXPECT_EQ(agg[0].replan, "on-idle");
  EXPECT_DOUBLE_EQ(agg[0].makespan_s.mean, 131.5);
  EXPECT_EQ(agg[1].replan, "on-change");
  EXPECT_DOUBLE_EQ(agg[1].makespan_s.mean, 121.5);
  const std::string table = format_aggregate_table(agg);
  EXPECT_NE(table.find("makespan_s"), std::string::npos) << table;
  EXPECT_EQ(table.find("gap_m"), std::string::npos) << table;
  EXPECT_NE(table.find("hungarian on-change"), std::string::npos) << table;
  EXPECT_NE(table.find("121.5"), std::string::npos) << table;
  testing::TempDir tmp("aggregate-replan");
  write_aggregate_csv(agg, tmp.file("aggregate.csv"));
  const std::string csv = testing::read_file(tmp.file("aggregate.csv"));
  EXPECT_NE(csv.find(",failure_outcomes,replan,radio_range,agreement_pct,valid_pct\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find(",on-change,,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace garcia::episode
