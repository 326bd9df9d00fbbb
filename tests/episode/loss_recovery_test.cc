// Decisions under loss, end to end (real sockets, real MuJoCo, lockstep): the default
// scenario with column-decided-corrected at 10, 20 and 30% loss of every UDP datagram and TCP
// message, over several seeds. Every episode must complete with agreement and validity, every
// robot on its target, and result.json must count what the recovery cost (docs/protocol.md,
// "Loss"). Ports 22300-22339 (22300 + percent, one pair per loss level; tests/port_blocks.cmake),
// addresses 127.0.<block>.x.
#include <gtest/gtest.h>

#include <cstdio>

#include "episode/default_scenario.h"
#include "episode/episode.h"
#include "test_support.h"
#include "test_options.h"

namespace garcia::episode {
namespace {

class LossRecovery : public ::testing::TestWithParam<int> {};

TEST_P(LossRecovery, DefaultScenarioCompletesOnEverySeed) {
  const int percent = GetParam();
  testing::install_warning_recorder();
  const int warnings_before = testing::g_mujoco_warnings.load();
  testing::TempDir tmp("loss" + std::to_string(percent));
  int host_resends = 0, repeats = 0, pulled_in = 0;
  std::uint64_t dropped = 0;
  constexpr int kSeeds = 8;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    Scenario s = default_scenario();
    s.allocator = {"column-decided-corrected", nlohmann::json::object(), ""};
    s.clock.mode = ClockMode::kLockstep;
    s.network.loss = percent / 100.0;
    s.network.udp_port = 22300 + percent;
    s.network.tcp_port = 22301 + percent;
    s.network.robot_base = "127.0." + std::to_string(60 + percent) + ".10";
    s.network.host_address = "127.0." + std::to_string(60 + percent) + ".2";
    s.seed = static_cast<std::uint64_t>(seed);
    s.outputs.dir = tmp.str();
    s.outputs.image = false;
    s.outputs.messages = false;
    s.outputs.trajectories = false;
    const EpisodeResult r = run_episode(s, testing::test_options()).result;
    EXPECT_EQ(r.outcome, Outcome::kCompleted) << percent << "% seed " << seed << ": " << r.reason;
    EXPECT_TRUE(r.agreement) << percent << "% seed " << seed;
    EXPECT_TRUE(r.valid) << percent << "% seed " << seed;
    for (const RobotOut& ro : r.robots) {
      ASSERT_TRUE(ro.distance_to_target_m) << percent << "% seed " << seed << " robot " << ro.index;
      EXPECT_LT(*ro.distance_to_target_m, 0.05) << percent << "% seed " << seed;
    }
    EXPECT_EQ(r.watchdog_fires, 0u);
    dropped += r.messages.dropped;
    host_resends += r.decision.host_resends;
    repeats += r.decision.where_repeats + r.decision.what_repeats;
    pulled_in += r.decision.pulled_in;
  }
  EXPECT_GT(dropped, 0u);
  EXPECT_GT(host_resends, 0) << "the host repeats its setup when there is loss";
  std::printf(
      "%d%% loss, %d seeds: %llu dropped, %d host resends, %d WHERE/WHAT repeats, "
      "%d robots pulled in\n",
      percent, kSeeds, static_cast<unsigned long long>(dropped), host_resends, repeats, pulled_in);
  EXPECT_EQ(testing::g_mujoco_warnings.load(), warnings_before);
}

INSTANTIATE_TEST_SUITE_P(Percent, LossRecovery, ::testing::Values(10, 20, 30));

}  // namespace
}  // namespace garcia::episode
