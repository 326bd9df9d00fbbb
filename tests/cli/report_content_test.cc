// What `arena report` (scripts/arena_report.py) shows, checked through report.html and
// report-data.json after real runs: the default episode's distance-to-target plot has one
// series per robot that starts at the start cell and ends where result.json says; a mission's
// headline counts the targets served; the robot table prints meanings, not Python's
// None/True/False; a sweep's intervals stay within what a metric can be, and an episode
// without a decision has no cost gap. Ports 33300-33399.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "../episode/test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;
using testing::TempDir;

using testing::arena_binary;

// `arena run [args]` into tmp/<out> then `arena report` on it; false after recording why.
bool run_and_report(const TempDir& tmp, const std::string& args, const std::string& out_dir,
                    int expect_run) {
  std::string out;
  const int rc = testing::run_command("cd '" + tmp.str() + "' && '" + arena_binary() +
                                          "' --log-level warn run --quiet --out " + out_dir +
                                          " " + args,
                                      &out);
  if (rc != expect_run) {
    ADD_FAILURE() << "arena run exited " << rc << ": " << out;
    return false;
  }
  if (testing::run_command("'" + arena_binary() + "' report '" + tmp.file(out_dir) + "'", &out) != 0) {
    ADD_FAILURE() << "arena report failed: " << out;
    return false;
  }
  return true;
}

// The robot table of report.html: the text between <h2>Robots</h2> and the next heading.
std::string robot_table(const std::string& html) {
  const auto from = html.find("<h2>Robots</h2>");
  const auto to = html.find("<h2>", from + 1);
  return from == std::string::npos ? "" : html.substr(from, to - from);
}

TEST(ReportContent, TheDefaultEpisodesDistancePlotHasEveryRobot) {
  TempDir tmp("report-distance");
  ASSERT_TRUE(run_and_report(tmp, "--no-image --udp-port 33300 --tcp-port 33301", "ep", 0));
  const json res = json::parse(testing::read_file(tmp.file("ep/result.json")));
  const json data = json::parse(testing::read_file(tmp.file("ep/report-data.json")));
  ASSERT_EQ(data["plots"].size(), 1u) << data.dump();
  const json& plot = data["plots"][0];
  EXPECT_EQ(plot["metric"], "distance_to_target_m");
  ASSERT_EQ(plot["series"].size(), res["robots"].size()) << plot.dump();
  // The thesis map: 0.5 m squares, the north-west corner of cell (0, 0) at (-2, 2.5).
  for (std::size_t i = 0; i < res["robots"].size(); ++i) {
    const json& r = res["robots"][i];
    const json& s = plot["series"][i];
    EXPECT_EQ(s["name"], r["address"]);
    ASSERT_GE(s["x"].size(), 10u);
    const double sx = -2.0 + (r["start"]["col"].get<int>() + 0.5) * 0.5;
    const double sy = 2.5 - (r["start"]["row"].get<int>() + 0.5) * 0.5;
    const double tx = -2.0 + (r["target_cell"]["col"].get<int>() + 0.5) * 0.5;
    const double ty = 2.5 - (r["target_cell"]["row"].get<int>() + 0.5) * 0.5;
    EXPECT_NEAR(s["mean"][0].get<double>(), std::hypot(sx - tx, sy - ty), 0.02) << i;
    // It ends where the run ended: result.json's distance from the target cell's centre.
    EXPECT_NEAR(s["mean"].back().get<double>(), r["distance_to_target_m"].get<double>(), 0.01)
        << i;
    EXPECT_NEAR(s["x"].back().get<double>(), res["sim_time_s"].get<double>(), 0.1) << i;
  }
  const std::string html = testing::read_file(tmp.file("ep/report.html"));
  EXPECT_NE(html.find("<b>completed</b>: reached 3 of 3 robots with a target"), std::string::npos);
  const std::string table = robot_table(html);
  ASSERT_FALSE(table.empty());
  for (const char* python : {">None<", ">False<", ">True<"}) {
    EXPECT_EQ(table.find(python), std::string::npos) << python << " in " << table;
  }
  EXPECT_NE(table.find("<td>yes</td>"), std::string::npos) << table;  // reached
}

// robot-failure.json: robot 1 fails at 6 s, the others serve all 3 targets. The headline used
// to say "reached 1 of 2" (the robots' last targets); a mission is judged by what it served.
TEST(ReportContent, AMissionsHeadlineCountsServedTargets) {
  TempDir tmp("report-mission");
  const std::string scenario = (testing::source_dir() / "scenarios/robot-failure.json").string();
  ASSERT_TRUE(run_and_report(tmp, "'" + scenario + "' --no-image --udp-port 33310 --tcp-port 33311",
                             "ep", 0));
  const json res = json::parse(testing::read_file(tmp.file("ep/result.json")));
  int served = 0;
  for (const json& t : res["mission"]["targets"]) served += t["served_s"].is_null() ? 0 : 1;
  ASSERT_EQ(served, 3);
  const std::string html = testing::read_file(tmp.file("ep/report.html"));
  EXPECT_NE(html.find("<b>completed</b>: served 3 of 3 targets in "), std::string::npos)
      << html.substr(0, 2000);
  EXPECT_EQ(html.find("reached 1 of 2"), std::string::npos);
  const std::string table = robot_table(html);
  for (const char* python : {">None<", ">False<", ">True<"}) {
    EXPECT_EQ(table.find(python), std::string::npos) << python << " in " << table;
  }
  // The failed robot's distance line stops at its failure (6 s); the others' run to the end.
  const json data = json::parse(testing::read_file(tmp.file("ep/report-data.json")));
  ASSERT_EQ(data["plots"].size(), 1u);
  for (const json& s : data["plots"][0]["series"]) {
    ASSERT_FALSE(s["x"].empty());
    if (s["name"] == res["robots"][1]["address"]) {
      EXPECT_LE(s["x"].back().get<double>(), 6.0 + 0.05) << s.dump();
    }
  }
}

// A sweep with an allocator that never decides (the plugin answers out of range) beside
// hungarian: the no_decision rows have no cost gap (it was -optimal, dragging means and
// intervals below 0); every plotted interval is within what its metric can be, and the
// reached-% axis within 0..100 (it ran 96-104 when every point was 100).
TEST(ReportContent, SweepIntervalsStayWithinTheirMetricsBounds) {
  TempDir tmp("report-bounds");
  const json spec = {
      {"base", json::parse(R"({"robots": [{"row": 9, "col": 1}, {"row": 9, "col": 4}],
                               "targets": [{"row": 5, "col": 1}, {"row": 6, "col": 4}],
                               "time_limit_s": 60, "outputs": {"image": false}})")},
      {"allocators", {"hungarian"}},
      {"allocator_plugins", {GARCIA_BAD_OUT_OF_RANGE_PLUGIN}},
      {"robots", {2, 3}},
      {"out", "sw"},
      {"base_port", 33320}};
  std::ofstream(tmp.file("spec.json")) << spec.dump(2);
  std::string out;
  // Every episode ran to an outcome (no_decision is one): exit 0.
  ASSERT_EQ(testing::run_command("'" + arena_binary() + "' --log-level error sweep '" +
                                     tmp.file("spec.json") + "' --quiet -j 2",
                                 &out),
            0)
      << out;
  const std::string summary = testing::read_file(tmp.file("sw/summary.csv"));
  // A no_decision row: agreement and valid n/a, then no chosen cost, the optimum, no gap.
  EXPECT_TRUE(std::regex_search(summary, std::regex(",no_decision,6,[^\n]*,n/a,n/a,,[0-9.]+,,,")))
      << summary;
  ASSERT_EQ(testing::run_command("'" + arena_binary() + "' report '" + tmp.file("sw") + "'", &out), 0)
      << out;
  const json data = json::parse(testing::read_file(tmp.file("sw/report-data.json")));
  int gap_plots = 0, reached_plots = 0;
  for (const json& p : data["plots"]) {
    ASSERT_TRUE(p.contains("ylim")) << p["file"];
    EXPECT_GE(p["ylim"][0].get<double>(), 0.0) << p["file"];
    for (const json& s : p["series"]) {
      for (std::size_t k = 0; k < s["mean"].size(); ++k) {
        if (s["mean"][k].is_null()) continue;
        EXPECT_GE(s["low"][k].get<double>(), 0.0) << p["file"] << " " << s["name"];
        EXPECT_LE(s["low"][k].get<double>(), s["mean"][k].get<double>());
        EXPECT_GE(s["high"][k].get<double>(), s["mean"][k].get<double>());
      }
    }
    if (p["metric"] == "reached_pct") {
      ++reached_plots;
      EXPECT_LE(p["ylim"][1].get<double>(), 100.0) << p.dump();
      for (const json& s : p["series"]) {
        for (const json& h : s["high"]) {
          if (!h.is_null()) EXPECT_LE(h.get<double>(), 100.0) << p.dump();
        }
      }
    }
    if (p["metric"] == "cost_gap_m") {
      ++gap_plots;
      for (const json& s : p["series"]) {
        if (s["name"] == "bad-output") {  // never decided: no gap at all
          EXPECT_EQ(s["n"], json::array({0, 0})) << s.dump();
        } else {
          EXPECT_EQ(s["n"], json::array({1, 1})) << s.dump();
        }
      }
    }
  }
  EXPECT_EQ(gap_plots, 1);
  EXPECT_EQ(reached_plots, 1);
  // aggregate.csv agrees: the plugin's groups have no gap samples.
  const std::string agg = testing::read_file(tmp.file("sw/aggregate.csv"));
  EXPECT_NE(agg.find("\nbad-output,"), std::string::npos) << agg;
}

}  // namespace
}  // namespace garcia::episode
