// Whole default episodes under control auth (lockstep, real MuJoCo, loopback; ports
// 34400-34405, a pair per TEST): keyed, the robots drive exactly as unkeyed ones (same
// trajectories, same assignment; only the tags' bytes differ), and a keyed team completes while
// a program bound to the host's address keeps sending forged QUIT, STOP and BEGIN.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <thread>

#include "episode/default_scenario.h"
#include "episode/episode.h"
#include "episode/scenario_json.h"
#include "net/tcp_client.h"
#include "net/udp_socket.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

using testing::read_file;
using testing::TempDir;

class EpisodeAuthTest : public testing::NoMujocoWarnings {};

Scenario keyed(int udp, const TempDir& tmp, bool key) {
  Scenario s = default_scenario();
  s.network.udp_port = udp;
  s.network.tcp_port = udp + 1;
  s.outputs.dir = tmp.file("out");
  s.outputs.image = false;
  if (key) {
    std::ofstream(tmp.file("team.key"))
        << "k1 4f3e2d1c0b0a09080706050403020100f0e1d2c3b4a5968778695a4b3c2d1e0f\n";
    s.network.control_key_file = tmp.file("team.key");
  }
  return s;
}

TEST_F(EpisodeAuthTest, KeyedRobotsDriveExactlyAsUnkeyedOnes) {
  TempDir plain("auth-plain"), signed_dir("auth-keyed");
  const EpisodeRun a = run_episode(keyed(34400, plain, false));
  const EpisodeRun b = run_episode(keyed(34402, signed_dir, true));
  write_episode_outputs(a);
  write_episode_outputs(b);
  ASSERT_EQ(a.result.outcome, Outcome::kCompleted) << a.result.reason;
  ASSERT_EQ(b.result.outcome, Outcome::kCompleted) << b.result.reason;
  EXPECT_EQ(a.result.assignment, b.result.assignment);
  EXPECT_EQ(read_file(plain.file("out/trajectories.csv")),
            read_file(signed_dir.file("out/trajectories.csv")));
  EXPECT_EQ(a.result.messages.total, b.result.messages.total);
  EXPECT_EQ(a.result.messages.by_type, b.result.messages.by_type);
  EXPECT_GT(b.result.messages.bytes, a.result.messages.bytes);  // the tags
  EXPECT_FALSE(a.result.messages.auth.has_value());
  ASSERT_TRUE(b.result.messages.auth.has_value());
  EXPECT_EQ(b.result.messages.auth->mode, "require");
  EXPECT_EQ(b.result.messages.auth->refused, 0u);
  EXPECT_EQ(b.result.messages.auth->untagged, 0u);
  EXPECT_EQ(testing::schema_errors("result.schema.json", signed_dir.file("out/result.json")), "");
}

TEST_F(EpisodeAuthTest, KeyedTeamCompletesWhileForgedCommandsArrive) {
  TempDir tmp("auth-attack");
  const Scenario s = keyed(34404, tmp, true);
  std::atomic<bool> stop{false};
  std::atomic<int> sent{0};
  // The issue's attack: a program on the host's address, UDP and TCP, plus a made-up tag.
  std::thread attacker([&] {
    net::UdpSocket udp(34404);
    const std::uint32_t host = 0x7f000002;
    net::TcpClientOptions once;
    once.connect_attempts = 1;
    const std::string forged[] = {
        "CONTROL|127.0.0.2|QUIT", "CONTROL|127.0.0.2|STOP", "CONTROL|127.0.0.2|BEGIN",
        "CONTROL|127.0.0.2|QUIT|A1:k1:0000000000000001:" + std::string(32, 'c')};
    while (!stop) {
      for (const std::string& f : forged) {
        udp.send_to(f, host, 0x7fffffff, 34404);
        for (std::uint32_t r = 0x7f00000a; r <= 0x7f00000c; ++r) {
          net::tcp_send_one_shot(host, r, 34405, f, once);
        }
        ++sent;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  const EpisodeRun run = run_episode(s);
  stop = true;
  attacker.join();
  const EpisodeResult& r = run.result;
  EXPECT_EQ(r.outcome, Outcome::kCompleted) << r.reason;
  EXPECT_EQ(r.reached, 3);
  EXPECT_TRUE(r.agreement);
  EXPECT_GT(sent.load(), 10);
  ASSERT_TRUE(r.messages.auth.has_value());
  EXPECT_GT(r.messages.auth->refused_by.count("untagged"), 0u);
  EXPECT_GT(r.messages.auth->refused_by.count("bad_tag"), 0u);
  for (const RobotOut& ro : r.robots) EXPECT_NE(ro.decision_outcome, "quit") << ro.index;
}

// The two scenario fields: a relative key file is the scenario file's neighbour; both are
// written out only when set, so an unkeyed scenario reads as it always did.
TEST(ScenarioAuthFieldsTest, RelativeKeyFileAndWrittenOnlyWhenSet) {
  TempDir tmp("auth-fields");
  std::filesystem::create_directories(tmp.file("sub"));
  std::ofstream(tmp.file("sub/s.json"))
      << R"({"robots": [{"row": 9, "col": 1}], "targets": [{"row": 1, "col": 2}],)"
      << R"( "network": {"control_key_file": "keys/team.key", "control_auth": "sign"}})";
  const Scenario s = load_scenario_file(tmp.file("sub/s.json"));
  EXPECT_EQ(s.network.control_key_file, tmp.file("sub/keys/team.key"));
  EXPECT_EQ(s.network.control_auth, "sign");
  const nlohmann::json j = to_json(s);
  EXPECT_EQ(j["network"]["control_key_file"], tmp.file("sub/keys/team.key"));
  EXPECT_EQ(j["network"]["control_auth"], "sign");
  const nlohmann::json plain = to_json(default_scenario());
  EXPECT_FALSE(plain["network"].contains("control_key_file"));
  EXPECT_FALSE(plain["network"].contains("control_auth"));
}

}  // namespace
}  // namespace garcia::episode
