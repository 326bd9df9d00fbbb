// Tests of src/cli/report_command.cc (and scripts/arena_report.py, which it runs): a report of
// a real 2 allocators x 2 team sizes x 2 seeds sweep and of one episode, checked through
// report-data.json (the numbers each plot was drawn from) and the PNG files; bad directories
// fail with a message. Ports 22650-22679 (a sweep's episode k uses base + 2k and base + 2k + 1).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "../episode/test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;
using testing::TempDir;

using testing::arena_binary;

bool is_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

// Three robots and targets on the thesis map, no image: the base of the test sweeps.
json small_base() {
  return json::parse(
      R"({"robots": [{"row": 9, "col": 1}, {"row": 9, "col": 4}, {"row": 9, "col": 6}],
                      "targets": [{"row": 5, "col": 1}, {"row": 6, "col": 4}, {"row": 2, "col": 6}],
                      "time_limit_s": 60, "outputs": {"image": false}})");
}

// Writes `spec` (its "out" is tmp's "sw"), runs `arena sweep` on it and `arena report` on the
// sweep directory; returns the report's output, or "" after recording why it failed.
std::string sweep_and_report(TempDir& tmp, const json& spec) {
  std::ofstream(tmp.file("spec.json")) << spec.dump(2);
  std::string out;
  if (testing::run_command("'" + arena_binary() + "' sweep '" + tmp.file("spec.json") + "' --quiet -j 2",
                           &out) != 0) {
    ADD_FAILURE() << "arena sweep failed: " << out;
    return "";
  }
  if (testing::run_command("'" + arena_binary() + "' report '" + tmp.file("sw") + "'", &out) != 0) {
    ADD_FAILURE() << "arena report failed: " << out;
    return "";
  }
  return out;
}

TEST(ReportCommand, SweepReportHasOnePlotPerMetricWithASeriesPerAllocator) {
  TempDir tmp("cli-report");
  const json spec = {{"base", small_base()},  {"allocators", {"column-decided", "hungarian"}},
                     {"robots", {2, 3}},      {"seeds", {1, 2}},
                     {"out", tmp.file("sw")}, {"base_port", 22650}};
  const std::string out = sweep_and_report(tmp, spec);
  ASSERT_FALSE(out.empty());
  EXPECT_NE(out.find("report.html"), std::string::npos) << out;
  const json data = json::parse(testing::read_file(tmp.file("sw/report-data.json")));
  EXPECT_EQ(data["kind"], "sweep");
  EXPECT_EQ(data["episodes"], 8);
  EXPECT_EQ(data["series_axis"], "allocator");
  EXPECT_EQ(data["varied_axes"], json::array({"robots"}));
  ASSERT_EQ(data["plots"].size(), 9u);  // every metric against the one varied axis
  std::set<std::string> metrics;
  const std::string html = testing::read_file(tmp.file("sw/report.html"));
  for (const json& p : data["plots"]) {
    metrics.insert(p["metric"].get<std::string>());
    EXPECT_EQ(p["axis"], "robots");
    ASSERT_EQ(p["series"].size(), 2u) << p.dump();  // one series per allocator
    EXPECT_EQ(p["series"][0]["name"], "column-decided");
    EXPECT_EQ(p["series"][1]["name"], "hungarian");
    for (const json& s : p["series"]) {
      EXPECT_EQ(s["x"], json::array({2.0, 3.0}));
      EXPECT_EQ(s["n"], json::array({2, 2})) << p["metric"];  // two seeds a point
    }
    const std::string file = tmp.file("sw/" + p["file"].get<std::string>());
    EXPECT_TRUE(is_png(file)) << file;
    EXPECT_NE(html.find("alt='" + p["file"].get<std::string>() + "' src='data:image/png;base64,"),
              std::string::npos)
        << "plot not embedded: " << p["file"];
  }
  EXPECT_EQ(metrics.count("reached_pct"), 1u);
  EXPECT_EQ(metrics.count("cost_gap_m"), 1u);
  EXPECT_EQ(metrics.count("valid_pct"), 1u);
  EXPECT_EQ(metrics.count("agreement_pct"), 1u);
  // Every robot of this easy layout reaches its target, and every run agrees on a valid
  // assignment: 100% at both sizes.
  for (const json& p : data["plots"]) {
    const std::string m = p["metric"];
    if (m != "reached_pct" && m != "valid_pct" && m != "agreement_pct") continue;
    for (const json& s : p["series"]) EXPECT_EQ(s["mean"], json::array({100.0, 100.0})) << m;
  }
  EXPECT_NE(html.find("<h2>Conditions</h2>"), std::string::npos);
}

TEST(ReportCommand, AxesThatVaryTogetherArePlottedOnce) {
  TempDir tmp("cli-report-together");
  const json spec = {{"base", small_base()}, {"allocators", {"column-decided", "hungarian"}},
                     {"robots", {2, 3}},     {"targets", "robots"},
                     {"seeds", {1}},         {"out", tmp.file("sw")},
                     {"base_port", 22670}};
  const std::string out = sweep_and_report(tmp, spec);
  ASSERT_FALSE(out.empty());
  const json data = json::parse(testing::read_file(tmp.file("sw/report-data.json")));
  EXPECT_EQ(data["varied_axes"], json::array({"robots", "targets"}));
  EXPECT_EQ(data["plotted_axes"], json::array({"robots"}));
  EXPECT_EQ(data["varies_with"], json({{"targets", "robots"}}));
  for (const json& p : data["plots"]) EXPECT_EQ(p["axis"], "robots") << p["file"];
  const std::string html = testing::read_file(tmp.file("sw/report.html"));
  EXPECT_NE(html.find("targets varies with robots"), std::string::npos);
}

TEST(ReportCommand, EpisodeReportAndBadDirectories) {
  TempDir tmp("cli-report-episode");
  std::string out;
  ASSERT_EQ(testing::run_command("cd '" + tmp.str() + "' && '" + arena_binary() +
                                     "' run --quiet --out ep --udp-port 22666 --tcp-port 22667",
                                 &out),
            0)
      << out;
  ASSERT_EQ(testing::run_command("'" + arena_binary() + "' report '" + tmp.file("ep") + "'", &out), 0)
      << out;
  const json data = json::parse(testing::read_file(tmp.file("ep/report-data.json")));
  EXPECT_EQ(data["kind"], "episode");
  const std::string html = testing::read_file(tmp.file("ep/report.html"));
  EXPECT_NE(html.find("<b>completed</b>"), std::string::npos);
  EXPECT_NE(html.find("alt='paths.png' src='data:image/png;base64,"), std::string::npos);
  // Neither a sweep nor an episode; not a directory; a CSV that is not a sweep summary.
  std::filesystem::create_directories(tmp.file("empty"));
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' report '" + tmp.file("empty") + "'", &out), 1);
  EXPECT_NE(out.find("neither summary.csv"), std::string::npos) << out;
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' report '" + tmp.file("nope") + "'", &out), 1);
  EXPECT_NE(out.find("is not a directory"), std::string::npos) << out;
  std::filesystem::create_directories(tmp.file("bad"));
  std::ofstream(tmp.file("bad/summary.csv")) << "a,b\n1,2\n";
  EXPECT_EQ(testing::run_command("'" + arena_binary() + "' report '" + tmp.file("bad") + "'", &out), 1);
  EXPECT_NE(out.find("is not a sweep summary"), std::string::npos) << out;
  EXPECT_EQ(testing::run_command(
                "'" + arena_binary() + "' report '" + tmp.file("ep") + "' --python /bin/false", &out),
            1);
  EXPECT_NE(out.find("apt-get install python3-matplotlib"), std::string::npos) << out;
}

}  // namespace
}  // namespace garcia::episode
