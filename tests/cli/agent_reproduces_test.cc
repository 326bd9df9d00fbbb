// `arena agent --seed S --index I` reproduces robot I of an in-process run with seed S: its
// random streams (beacon intervals here) come from the same derivation (agents/agent_rng.h)
// and its timers start at the clock's time 0 whatever the thread timing. The binary runs
// on its own, realtime at rtf 20 with no body; the same robot is stepped in-process through
// AgentCore. Loopback 127.0.73.10, ports 24410-24411.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../agents/ideal_body.h"
#include "../episode/test_support.h"
#include "agents/agent_core.h"
#include "agents/agent_rng.h"

namespace garcia::agents {
namespace {

constexpr SimNanos kTick = 10'000'000;  // the control tick
constexpr double kRunS = 20;            // --time-limit

// Sim times of the beacons robot `index` of a run with `seed` sends in its first kRunS s.
std::vector<SimNanos> in_process_beacons(std::uint64_t seed, int index) {
  alloc::AllocatorRegistry registry;
  testing::IdealBody body("r" + std::to_string(index));
  AgentConfig cfg;
  cfg.address = "127.0.73.10";
  AgentCore core(cfg, registry, body, agent_rng(seed, index));
  std::vector<SimNanos> times;
  auto collect = [&](SimNanos now) {
    for (const Outgoing& o : core.take_outbox()) {
      if (std::holds_alternative<net::Beacon>(o.message.body)) times.push_back(now);
    }
  };
  core.start(0);
  collect(0);
  for (SimNanos now = kTick; now <= from_seconds(kRunS); now += kTick) {
    core.on_tick(now);
    collect(now);
  }
  return times;
}

// No beacon is due within a second of the end: the run's last ticks cannot change the count.
bool clear_of_the_end(const std::vector<SimNanos>& times) {
  return times.empty() || times.back() < from_seconds(kRunS - 1.0);
}

TEST(AgentReproduces, StandaloneRobotBeaconsAsTheInProcessRobotOfTheSameSeedAndIndex) {
  // A seed whose schedule is clear of the end, and whose index 2 and 3 differ (so the index
  // is shown to matter, not only the seed).
  std::uint64_t seed = 0;
  std::vector<SimNanos> want;
  for (std::uint64_t s = 1; s < 200 && seed == 0; ++s) {
    want = in_process_beacons(s, 2);
    if (clear_of_the_end(want) && in_process_beacons(s, 3) != want) seed = s;
  }
  ASSERT_NE(seed, 0u);
  episode::testing::TempDir tmp("agent-reproduces");
  const std::string result = tmp.file("robot.json");
  std::string out;
  const int rc = episode::testing::run_command(
      "timeout 60 '" + std::string(GARCIA_BINARY_DIR) +
          "/arena' --log-level warn agent --address 127.0.73.10 --broadcast 127.255.255.255 "
          "--udp-port 24410 --tcp-port 24411 --body none --rtf 20 --time-limit " +
          std::to_string(static_cast<int>(kRunS)) + " --seed " + std::to_string(seed) +
          " --index 2 --result '" + result + "'",
      &out);
  ASSERT_EQ(rc, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(result));
  EXPECT_EQ(j.at("ended"), "time-limit");
  EXPECT_EQ(j.at("beacons_sent").get<std::size_t>(), want.size())
      << "seed " << seed << ": in-process robot 2 beacons " << want.size() << " times";
}

}  // namespace
}  // namespace garcia::agents
