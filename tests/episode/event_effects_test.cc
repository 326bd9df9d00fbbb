// Tests of src/episode/event_effects.*: what stall and loss events become for the bodies, the
// fault layer and the host, without running anything.
#include "episode/event_effects.h"

#include <gtest/gtest.h>

namespace garcia::episode {
namespace {

Scenario three_robots(std::vector<EventSpec> events) {
  Scenario s;
  s.robots.resize(3);
  s.events = std::move(events);
  return s;
}

EventSpec event(EventKind k, double at_s, int robot, double for_s, double p = 0) {
  EventSpec e;
  e.kind = k;
  e.at_s = at_s;
  e.robot = robot;
  e.for_s = for_s;
  e.p = p;
  return e;
}

TEST(StallWindows, JamFromAtUntilAtPlusForAndOverlapsUnite) {
  const StallWindows w(
      three_robots({event(EventKind::kStall, 2, 1, 3), event(EventKind::kStall, 4, 1, 4),
                    event(EventKind::kFail, 5, 2, 0)}));
  EXPECT_FALSE(w.empty());
  EXPECT_FALSE(w.blocked(1, from_seconds(1.99)));
  EXPECT_TRUE(w.blocked(1, from_seconds(2)));
  EXPECT_TRUE(w.blocked(1, from_seconds(4.5)));  // both
  EXPECT_TRUE(w.blocked(1, from_seconds(5.5)));  // the second only
  EXPECT_TRUE(w.blocked(1, from_seconds(7.99)));
  EXPECT_FALSE(w.blocked(1, from_seconds(8)));
  for (double t : {0.0, 3.0, 6.0}) {
    EXPECT_FALSE(w.blocked(0, from_seconds(t)));
    EXPECT_FALSE(w.blocked(2, from_seconds(t)));  // a fail is no stall
  }
  EXPECT_FALSE(w.blocked(7, from_seconds(3)));  // no such robot
  EXPECT_TRUE(StallWindows(three_robots({})).empty());
}

TEST(LossBursts, EachLossEventIsAWindowAtItsRate) {
  const Scenario s =
      three_robots({event(EventKind::kStall, 1, 0, 2), event(EventKind::kLoss, 20, -1, 5, 0.5),
                    event(EventKind::kLoss, 22, -1, 1, 0.25)});
  const std::vector<net::LossBurst> b = loss_bursts(s);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].from, from_seconds(20));
  EXPECT_EQ(b[0].until, from_seconds(25));
  EXPECT_DOUBLE_EQ(b[0].p, 0.5);
  EXPECT_EQ(b[1].from, from_seconds(22));
  EXPECT_EQ(b[1].until, from_seconds(23));
  EXPECT_DOUBLE_EQ(b[1].p, 0.25);
}

TEST(SetupResend, OnlyABurstDuringTheSetupStretchesIt) {
  Scenario s = three_robots({});
  EXPECT_EQ(setup_resend_for_s(s), 0);  // lossless: each setup message once, as the thesis
  s.network.loss = 0.1;
  EXPECT_EQ(setup_resend_for_s(s), kLossResendForS);
  s.events = {event(EventKind::kLoss, 30, -1, 5, 0.5)};  // later: the host is left alone
  EXPECT_EQ(setup_resend_for_s(s), kLossResendForS);
  s.network.loss = 0;
  EXPECT_EQ(setup_resend_for_s(s), 0);
  s.events = {event(EventKind::kLoss, 2, -1, 5, 0.5)};
  EXPECT_DOUBLE_EQ(setup_resend_for_s(s), 2 + 5 + kLossResendForS);
  s.events = {event(EventKind::kLoss, 2, -1, 5, 0)};  // p = 0 loses nothing
  EXPECT_EQ(setup_resend_for_s(s), 0);
}

}  // namespace
}  // namespace garcia::episode
