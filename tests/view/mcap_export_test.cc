// Tests of src/view/mcap_export.* and `arena export` / `arena run --mcap` through the binary:
// the files open in MCAP's reference reader @mcap/core (mcap_check.js: through the summary
// and indexes, every CRC, per-channel counts equal trajectories.csv and messages.jsonl, poses
// and protocol records equal their rows, an indexed seek), zstd and uncompressed; bad options
// fail with a message. Ports 32000-32011 on loopback (view_fixture.h).
#include "view_fixture.h"

namespace garcia::view::testing {
namespace {

std::string check_mcap(const std::string& file, const std::string& dir, const char* compression,
                       nlohmann::json* summary) {
  std::string out;
  const int rc = run_node("mcap_check.js", "'" + file + "' '" + dir + "' " + compression, &out);
  *summary = last_json_line(out);
  return rc == 0 ? "" : "exit " + std::to_string(rc) + ": " + out;
}

TEST(McapExport, RunMcapOpensInTheReferenceReader) {
  const RunEpisode& r = default_run();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json s;
  EXPECT_EQ(check_mcap(r.mcap(), r.dir->str(), "zstd", &s), "");
  ASSERT_TRUE(s.is_object());
  EXPECT_GT(s["counts"].value("/scene", 0), 0);
  EXPECT_GT(s["counts"].value("/log", 0), 0);
  EXPECT_GT(s["counts"].value("/mission/events", 0), 0);
}

TEST(McapExport, ExportWithoutCompressionOpensToo) {
  const RunEpisode& r = default_run();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string file = r.dir->file("plain.mcap");
  std::string out;
  ASSERT_EQ(run_command("'" + arena() + "' export '" + r.dir->str() + "' --mcap '" + file +
                            "' --compression none",
                        &out),
            0)
      << out;
  EXPECT_NE(out.find("wrote " + file), std::string::npos) << out;
  nlohmann::json s;
  EXPECT_EQ(check_mcap(file, r.dir->str(), "none", &s), "");
}

TEST(McapExport, FailureMissionHasItsEvents) {
  const RunEpisode& r = failure_run();
  nlohmann::json s;
  EXPECT_EQ(check_mcap(r.mcap(), r.dir->str(), "zstd", &s), "") << r.output;
  ASSERT_TRUE(s.is_object());
  // 3 appear, 3+ assigned, 3 served, the scenario's fail event and the failure itself.
  EXPECT_GE(s["counts"].value("/mission/events", 0), 11);
}

TEST(McapExport, BadOptionsFailWithAMessage) {
  const RunEpisode& r = default_run();
  std::string out;
  EXPECT_EQ(run_command("'" + arena() + "' export '" + r.dir->str() + "' --mcap '" +
                            r.dir->file("x.mcap") + "' --compression lz9",
                        &out),
            1);
  EXPECT_NE(out.find("zstd or none"), std::string::npos) << out;
  EXPECT_EQ(run_command("'" + arena() + "' export '" + r.dir->str() + "' --mcap /nonexistent-dir/x.mcap", &out), 1);
  EXPECT_NE(out.find("/nonexistent-dir/x.mcap"), std::string::npos) << out;
}

}  // namespace
}  // namespace garcia::view::testing
