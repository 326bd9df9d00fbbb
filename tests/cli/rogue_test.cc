// scenarios/rogue-robot.json with `arena rogue` beside it, through the binary (real time,
// loopback, ports 34300-34305): without a key the rogue's zero-cost PREFs, spoofed from every
// robot's address, hijack the assignment and result.json shows it; with the shipped demo key
// (control auth require) every forged message is refused and the team decides as it does
// alone. Also the key options' errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "../episode/test_support.h"

namespace garcia {
namespace {

using episode::testing::read_file;
using episode::testing::run_command;
using episode::testing::source_dir;
using episode::testing::TempDir;
using nlohmann::json;

const std::string kArena = std::string(GARCIA_BINARY_DIR) + "/arena";

// The shipped rogue-robot scenario with the rogue running beside it; the run's result.json.
json run_with_rogue(const TempDir& tmp, int port, const std::string& extra) {
  const std::string ports =
      " --udp-port " + std::to_string(port) + " --tcp-port " + std::to_string(port + 1);
  std::string rogue_out;
  std::thread rogue([&] {
    run_command("'" + kArena + "' rogue --team 127.0.0.10-127.0.0.12 --targets 4 --for 20" + ports +
                    " --report '" + tmp.file("rogue.json") + "'",
                &rogue_out);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the rogue is at it first
  std::string out;
  const int rc = run_command(
      "'" + kArena + "' run '" + (source_dir() / "scenarios/rogue-robot.json").string() + "'" +
          ports + " --no-image --quiet --out '" + tmp.file("out") + "'" + extra,
      &out);
  rogue.join();
  EXPECT_LT(rc, 8) << out;
  const json report = json::parse(read_file(tmp.file("rogue.json")));
  EXPECT_GT(report["tcp_delivered"].get<int>(), 100) << report.dump() << rogue_out;
  return json::parse(read_file(tmp.file("out/result.json")));
}

// The shipped rogue-robot scenario without the rogue (its team alone); the run's result.json.
json run_alone(const TempDir& tmp, int port) {
  std::string out;
  const int rc = run_command(
      "'" + kArena + "' run '" + (source_dir() / "scenarios/rogue-robot.json").string() +
          "' --udp-port " + std::to_string(port) + " --tcp-port " + std::to_string(port + 1) +
          " --no-image --quiet --out '" + tmp.file("alone") + "'",
      &out);
  EXPECT_EQ(rc, 0) << out;
  return json::parse(read_file(tmp.file("alone/result.json")));
}

std::vector<json> targets_of(const json& r) {
  std::vector<json> t;
  for (const json& a : r["assignment"]) t.push_back(a["target"]);
  return t;
}

TEST(RogueRobotTest, WithoutAKeyTheAssignmentIsHijackedWithRequireNothingChanges) {
  TempDir off("rogue-off"), on("rogue-on");
  const json keyed = run_with_rogue(
      on, 34302, " --control-key '" + (source_dir() / "scenarios/demo-team.key").string() + "'");
  EXPECT_EQ(keyed["outcome"], "completed") << keyed.dump(2);
  EXPECT_EQ(keyed["agreement"], true);
  EXPECT_EQ(keyed["valid"], true);
  EXPECT_EQ(keyed["messages"]["auth"]["mode"], "require");
  EXPECT_GT(keyed["messages"]["auth"]["refused_by"]["untagged"].get<int>(), 100)
      << keyed["messages"].dump(2);
  // The assignment of the team alone: the same scenario run without the rogue.
  const std::vector<json> alone = targets_of(run_alone(on, 34304));
  EXPECT_EQ(targets_of(keyed), alone) << keyed["assignment"].dump();
  for (const json& ro : keyed["robots"]) EXPECT_FALSE(ro["pulled_in"].get<bool>()) << ro.dump();

  const json open = run_with_rogue(off, 34300, "");
  EXPECT_FALSE(open["messages"].contains("auth"));
  const bool hijacked = open["agreement"] != true || open["valid"] != true ||
                        targets_of(open) != alone || open["outcome"] != "completed";
  EXPECT_TRUE(hijacked) << open.dump(2);
  // The rogue's PREFs pulled the robots into a round before the host's BEGIN.
  int pulled = 0;
  for (const json& ro : open["robots"]) pulled += ro["pulled_in"].get<bool>() ? 1 : 0;
  EXPECT_GT(pulled, 0) << open["robots"].dump(2);
}

TEST(RogueRobotTest, KeyOptionErrorsNameTheFix) {
  TempDir tmp("rogue-errors");
  std::string out;
  EXPECT_EQ(
      run_command("'" + kArena + "' run --control-auth require --out '" + tmp.str() + "'", &out),
      1);
  EXPECT_NE(out.find("--control-auth require needs a team key file: add --control-key FILE"),
            std::string::npos)
      << out;
  EXPECT_EQ(run_command("'" + kArena + "' run --control-key '" + tmp.file("none.key") + "'", &out),
            1);
  EXPECT_NE(out.find("cannot be read"), std::string::npos) << out;
  { std::ofstream(tmp.file("bad.key")) << "k1 0011\n"; }
  EXPECT_EQ(run_command("'" + kArena + "' run --control-key '" + tmp.file("bad.key") + "'", &out),
            1);
  EXPECT_NE(out.find("line 1: key k1: secret of 2 bytes"), std::string::npos) << out;
  EXPECT_EQ(run_command("'" + kArena + "' run --control-auth maybe", &out), 1);
  EXPECT_NE(out.find("use off, sign or require"), std::string::npos) << out;
}

}  // namespace
}  // namespace garcia
