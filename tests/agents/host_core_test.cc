// Tests of src/agents/host_core.*: the script's setup and BEGIN and a mission's fed rounds (TAR
// to each robot, BEGIN by UDP and TCP a tick later), without sockets.
#include "agents/host_core.h"

#include <gtest/gtest.h>

#include <string>

namespace garcia::agents {
namespace {

constexpr SimNanos kTick = 10'000'000;  // 10 ms

HostScript two_robots() {
  HostScript s;
  s.robots = {{"127.0.0.10", {9, 1}, net::Dir::kN}, {"127.0.0.11", {9, 4}, net::Dir::kN}};
  s.targets = {{1, 2}};
  s.wait_for_robots_s = 0;
  return s;
}

int count(const std::vector<Outgoing>& out, const char* type, net::Transport via) {
  int n = 0;
  for (const Outgoing& o : out)
    n += o.via == via && std::string(net::qualified_type_name(o.message.body)) == type ? 1 : 0;
  return n;
}

// Runs the host's ticks from `from` for `ticks` ticks; returns everything it queued.
std::vector<Outgoing> run(HostCore& h, SimNanos from, int ticks) {
  std::vector<Outgoing> all;
  for (int i = 0; i < ticks; ++i) {
    h.on_tick(from + i * kTick);
    for (Outgoing& o : h.take_outbox()) all.push_back(std::move(o));
  }
  return all;
}

TEST(HostCoreFeed, RoundsComeOnlyAfterTheScriptsBeginAndBeginFollowsTar) {
  HostCore h("127.0.0.2");
  int asked = 0;
  std::optional<std::vector<net::Cell>> next;
  h.set_round_feed([&](SimNanos) {
    ++asked;
    std::optional<std::vector<net::Cell>> out;
    out.swap(next);
    return out;
  });
  h.run_script(two_robots(), 0);
  next = std::vector<net::Cell>{{3, 7}, {5, 4}};
  // Setup, then BEGIN after begin_delay_s (0.5 s): the feed is not asked before.
  std::vector<Outgoing> setup = run(h, 0, 50);
  EXPECT_EQ(asked, 0);
  EXPECT_EQ(count(setup, "CONTROL.TAR", net::Transport::kTcp), 2);
  std::vector<Outgoing> begin = run(h, 50 * kTick, 1);
  EXPECT_EQ(count(begin, "CONTROL.BEGIN", net::Transport::kUdp), 1);
  EXPECT_EQ(asked, 0);
  EXPECT_EQ(h.script_phase(), ScriptPhase::kDone);
  // Next tick: the feed gives a round: TAR of its targets to each robot, no BEGIN yet.
  std::vector<Outgoing> tar = run(h, 51 * kTick, 1);
  EXPECT_EQ(asked, 1);
  ASSERT_EQ(count(tar, "CONTROL.TAR", net::Transport::kTcp), 2);
  EXPECT_EQ(count(tar, "CONTROL.BEGIN", net::Transport::kUdp), 0);
  const auto& t = std::get<net::ControlTar>(tar[0].message.body);
  EXPECT_EQ(t.targets, (std::vector<net::Cell>{{3, 7}, {5, 4}}));
  EXPECT_EQ(h.targets(), t.targets);
  // The tick after: BEGIN by broadcast and by TCP to each robot; the feed is not asked then.
  std::vector<Outgoing> go = run(h, 52 * kTick, 1);
  EXPECT_EQ(count(go, "CONTROL.BEGIN", net::Transport::kUdp), 1);
  EXPECT_EQ(count(go, "CONTROL.BEGIN", net::Transport::kTcp), 2);
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(h.feed_rounds(), 1);
  // Nothing due: nothing sent.
  EXPECT_TRUE(run(h, 53 * kTick, 5).empty());
  EXPECT_EQ(asked, 6);
}

TEST(HostCoreFeed, AnOffMapRoundIsRefused) {
  HostCore h("127.0.0.2");
  h.set_round_feed([](SimNanos) { return std::optional<std::vector<net::Cell>>({{{40, 1}}}); });
  h.run_script(two_robots(), 0);
  (void)run(h, 0, 51);  // setup and BEGIN
  EXPECT_THROW(h.on_tick(51 * kTick), std::invalid_argument);
  EXPECT_EQ(h.feed_rounds(), 0);
}

}  // namespace
}  // namespace garcia::agents
