// Tests of src/view/replay_page.* and src/cli/view_command.cc through the arena binary: the
// page `arena run --view` and `arena view` write, opened in Debian's chromium (replay_check.js:
// poses equal trajectories.csv, message count equals messages.jsonl, no console errors, a
// screenshot within tolerance of tests/view/expected/default-arena.png); bad directories fail
// with a message. Ports 32000-32011 on loopback (view_fixture.h).
#include <filesystem>
#include <fstream>

#include "view_fixture.h"

namespace garcia::view::testing {
namespace {

namespace fs = std::filesystem;
using episode::testing::read_file;

std::string check_page(const RunEpisode& r, const std::string& expected, nlohmann::json* summary) {
  std::string out;
  const std::string expected_path =
      expected == "-" ? "-" : std::string(GARCIA_VIEW_TEST_DIR) + "/expected/" + expected;
  const int rc = run_node("replay_check.js",
                          "'" + r.dir->file("replay.html") + "' '" + r.dir->str() + "' '" + expected_path +
                              "' '" + std::string(GARCIA_VIEW_OUT_DIR) + "/actual-" + (expected == "-" ? "failure.png" : expected) + "'",
                          &out);
  *summary = last_json_line(out);
  return rc == 0 ? "" : "exit " + std::to_string(rc) + ": " + out;
}

TEST(ReplayPage, RunViewWritesOneSelfContainedFile) {
  const RunEpisode& r = default_run();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = read_file(r.dir->file("replay.html"));
  ASSERT_FALSE(html.empty());
  EXPECT_NE(html.find("id=\"replay-state\""), std::string::npos);
  EXPECT_NE(html.find("id=\"replay-data\""), std::string::npos);
  for (const char* outside : {"<script src", "<link", "src=\"http", "href=\"http", "@import", "url("}) {
    EXPECT_EQ(html.find(outside), std::string::npos) << outside;
  }
}

TEST(ReplayPage, DefaultEpisodeInChromiumMatchesItsFiles) {
  const RunEpisode& r = default_run();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json summary;
  EXPECT_EQ(check_page(r, "default-arena.png", &summary), "");
  ASSERT_TRUE(summary.is_object());
  EXPECT_LT(summary["screenshot_diff"].get<double>(), 0.01);
  // At the end no robot of the default episode failed, and its 3 robots hold (or served) 3 of
  // the 4 targets.
  for (const auto& p : summary["end"]["phases"]) EXPECT_NE(p, "failed");
  int taken = 0;
  for (const auto& t : summary["end"]["targets"]) taken += t != "open";
  EXPECT_EQ(taken, 3) << summary["end"].dump();
}

TEST(ReplayPage, FailureMissionShowsTheFailedRobot) {
  const RunEpisode& r = failure_run();
  ASSERT_TRUE(fs::exists(r.dir->file("replay.html"))) << r.output;
  nlohmann::json summary;
  EXPECT_EQ(check_page(r, "-", &summary), "");
  ASSERT_TRUE(summary.is_object());
  EXPECT_EQ(summary["end"]["phases"][1], "failed");  // the scenario fails robot 1 at 6 s
  for (const auto& t : summary["end"]["targets"]) EXPECT_EQ(t, "served");
}

TEST(ReplayPage, ViewCommandWritesTheSamePage) {
  const RunEpisode& r = default_run();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string again = r.dir->file("again.html");
  std::string out;
  ASSERT_EQ(run_command("'" + arena() + "' view '" + r.dir->str() + "' --out '" + again + "'", &out), 0)
      << out;
  EXPECT_NE(out.find("wrote " + again), std::string::npos) << out;
  EXPECT_EQ(read_file(again), read_file(r.dir->file("replay.html")));
}

TEST(ReplayPage, BadDirectoriesFailWithAMessage) {
  TempDir tmp("view-bad");
  std::string out;
  EXPECT_EQ(run_command("'" + arena() + "' view '" + tmp.file("missing") + "'", &out), 1);
  EXPECT_NE(out.find("is not a directory"), std::string::npos) << out;
  std::ofstream(tmp.file("result.json")) << "{not json";
  EXPECT_EQ(run_command("'" + arena() + "' view '" + tmp.str() + "'", &out), 1);
  EXPECT_NE(out.find("result.json"), std::string::npos) << out;
  EXPECT_NE(out.find("not valid JSON"), std::string::npos) << out;
  // A real result without its trajectories: the message names the missing file.
  const RunEpisode& r = default_run();
  fs::copy_file(r.dir->file("result.json"), tmp.file("result.json"), fs::copy_options::overwrite_existing);
  EXPECT_EQ(run_command("'" + arena() + "' view '" + tmp.str() + "'", &out), 1);
  EXPECT_NE(out.find("trajectories.csv is missing"), std::string::npos) << out;
  EXPECT_EQ(out.find("Aborted"), std::string::npos) << out;
}

}  // namespace
}  // namespace garcia::view::testing
