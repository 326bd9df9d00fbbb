#include "core/lockstep_gate.h"

#include <gtest/gtest.h>
#include <poll.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "core/sim_clock.h"

namespace garcia {
namespace {

using namespace std::chrono_literals;

// Waits until the participant's tick fd is readable (or 5 s pass).
bool wait_tick(LockstepGate& gate, LockstepGate::ParticipantId id) {
  pollfd p{gate.tick_fd(id), POLLIN, 0};
  if (::poll(&p, 1, 5000) != 1) return false;
  gate.consume_tick(id);
  return true;
}

TEST(LockstepGate, WorldWaitsForEveryParticipant) {
  LockstepGate gate({ClockMode::kLockstep, 1.0, 5000ms});
  auto a = gate.join("a");
  auto b = gate.join("b");
  std::atomic<bool> done{false};
  std::thread world([&] {
    EXPECT_TRUE(gate.await_quiescence());
    done = true;
  });
  std::this_thread::sleep_for(50ms);
  EXPECT_FALSE(done.load());
  gate.park(a);
  std::this_thread::sleep_for(50ms);
  EXPECT_FALSE(done.load());  // b is still busy
  gate.park(b);
  world.join();
  EXPECT_TRUE(done.load());
}

TEST(LockstepGate, InFlightMessagesHoldTheWorld) {
  LockstepGate gate({ClockMode::kLockstep, 1.0, 5000ms});
  auto a = gate.join("a");
  gate.message_sent(2);
  gate.park(a);
  std::atomic<bool> done{false};
  std::thread world([&] {
    EXPECT_TRUE(gate.await_quiescence());
    done = true;
  });
  std::this_thread::sleep_for(50ms);
  EXPECT_FALSE(done.load());
  gate.message_handled();
  std::this_thread::sleep_for(50ms);
  EXPECT_FALSE(done.load());
  gate.message_handled();
  world.join();
  EXPECT_EQ(gate.stats().in_flight, 0);
}

// A message lost in transit (counted, never handled) with nobody busy: the tick is forced.
TEST(LockstepGate, WatchdogForcesTickAndCounts) {
  LockstepGate gate({ClockMode::kLockstep, 1.0, 100ms});
  auto a = gate.join("a");
  gate.message_sent(1);
  gate.park(a);
  auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(gate.await_quiescence());
  EXPECT_GE(std::chrono::steady_clock::now() - t0, 100ms);
  EXPECT_EQ(gate.stats().watchdog_fires, 1u);
  EXPECT_EQ(gate.stuck(), "");
  EXPECT_FALSE(gate.is_shut_down());
}

// A busy participant is never forced past, however long it takes (a forced tick would change
// what it does): one that computes for six watchdog periods is waited for...
TEST(LockstepGate, ABusyParticipantIsWaitedForNotForced) {
  LockstepGate gate({ClockMode::kLockstep, 1.0, 50ms, 5000ms});
  auto a = gate.join("slow");
  std::thread work([&] {
    std::this_thread::sleep_for(300ms);
    gate.park(a);
  });
  EXPECT_TRUE(gate.await_quiescence());
  work.join();
  EXPECT_EQ(gate.stats().watchdog_fires, 0u);
  EXPECT_EQ(gate.stuck(), "");
}

// ... and one busy without any progress for stuck_after ends the run: the gate shuts down and
// names it, with no tick forced.
TEST(LockstepGate, AParticipantStuckForStuckAfterEndsTheRunNamingIt) {
  LockstepGate gate({ClockMode::kLockstep, 1.0, 50ms, 300ms});
  gate.join("robot 7");
  auto b = gate.join("robot 8");
  gate.park(b);
  auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(gate.await_quiescence());
  EXPECT_GE(std::chrono::steady_clock::now() - t0, 300ms);
  EXPECT_EQ(gate.stuck(), " 'robot 7'");
  EXPECT_TRUE(gate.is_shut_down());
  EXPECT_EQ(gate.stats().watchdog_fires, 0u);
  // A crowd is named by its first five and counted.
  LockstepGate crowd({ClockMode::kLockstep, 1.0, 50ms, 100ms});
  for (int i = 0; i < 7; ++i) crowd.join("r" + std::to_string(i));
  EXPECT_FALSE(crowd.await_quiescence());
  EXPECT_EQ(crowd.stuck(), " 'r0' 'r1' 'r2' 'r3' 'r4' and 2 more");
}

// A slow tick is not a stuck one: messages handled one by one, each within the watchdog period
// but all together over several periods, must not fire it.
TEST(LockstepGate, WatchdogWaitsWhileTheTickStillMakesProgress) {
  LockstepGate gate({ClockMode::kLockstep, 1.0, 100ms});
  auto a = gate.join("a");
  gate.message_sent(6);
  gate.park(a);
  std::thread handler([&] {
    for (int i = 0; i < 6; ++i) {
      std::this_thread::sleep_for(50ms);  // 300 ms in all, three watchdog periods
      gate.message_handled();
    }
  });
  EXPECT_TRUE(gate.await_quiescence());
  handler.join();
  EXPECT_EQ(gate.stats().watchdog_fires, 0u);
  gate.message_sent(1);  // and one that never comes still fires it
  EXPECT_FALSE(gate.await_quiescence());
  EXPECT_EQ(gate.stats().watchdog_fires, 1u);
}

TEST(LockstepGate, LeftParticipantIsNotWaitedFor) {
  LockstepGate gate({ClockMode::kLockstep, 1.0, 5000ms});
  auto a = gate.join("a");
  gate.leave(a);
  EXPECT_TRUE(gate.await_quiescence());
}

// Plain threads as agents: each has a timer every 7 ticks; the world ticks 100 times. Every
// agent must see every tick exactly once and in order, whatever the thread timing.
// The gate counts busy participants instead of scanning them: every way in and out of "busy"
// (join, park twice, unpark, a tick, leave while busy or parked) must keep the count right.
TEST(LockstepGate, BusyCountFollowsParkUnparkTickAndLeave) {
  LockstepGate gate({ClockMode::kLockstep, 1.0, 30ms});
  auto busy = [&] { return gate.stats().busy; };
  auto a = gate.join("a");
  auto b = gate.join("b");
  EXPECT_EQ(busy(), 2);  // both start busy
  gate.park(a);
  gate.park(a);  // a second park changes nothing
  EXPECT_EQ(busy(), 1);
  gate.park(b);
  EXPECT_EQ(busy(), 0);
  EXPECT_TRUE(gate.await_quiescence());
  gate.unpark(a);
  gate.unpark(a);
  EXPECT_EQ(busy(), 1);
  gate.leave(a);  // busy when it left: no longer waited for
  EXPECT_EQ(busy(), 0);
  EXPECT_TRUE(gate.await_quiescence());
  gate.release_tick(10'000'000);  // b is busy again
  EXPECT_EQ(busy(), 1);
  gate.park(b);
  EXPECT_TRUE(gate.await_quiescence());
  gate.leave(b);  // parked when it left
  gate.park(b);   // a late park of a participant that left counts for nothing
  gate.unpark(b);
  EXPECT_EQ(busy(), 0);
  EXPECT_TRUE(gate.await_quiescence());
  auto c = gate.join("c");
  EXPECT_EQ(busy(), 1);
  gate.park(c);
  EXPECT_TRUE(gate.await_quiescence());
  EXPECT_EQ(gate.stats().watchdog_fires, 0u);
}

TEST(LockstepGate, AgentsSeeEveryTickInOrder) {
  LockstepGate gate({ClockMode::kLockstep, 1.0, 5000ms});
  SimClock clock;
  constexpr int kAgents = 4;
  constexpr int kTicks = 100;
  constexpr SimNanos kTick = 10'000'000;
  std::vector<LockstepGate::ParticipantId> ids;
  for (int i = 0; i < kAgents; ++i) ids.push_back(gate.join("agent"));
  std::vector<std::vector<SimNanos>> seen(kAgents);
  std::vector<std::thread> agents;
  for (int i = 0; i < kAgents; ++i) {
    agents.emplace_back([&, i] {
      gate.park(ids[i]);
      while (wait_tick(gate, ids[i]) && !gate.is_shut_down()) {
        seen[i].push_back(clock.now());
        gate.park(ids[i]);
      }
      gate.leave(ids[i]);
    });
  }
  for (int t = 1; t <= kTicks; ++t) {
    ASSERT_TRUE(gate.await_quiescence());
    clock.advance_to(t * kTick);
    gate.release_tick(clock.now());
  }
  ASSERT_TRUE(gate.await_quiescence());
  gate.shutdown();
  for (auto& th : agents) th.join();
  for (int i = 0; i < kAgents; ++i) {
    ASSERT_EQ(seen[i].size(), static_cast<size_t>(kTicks));
    for (int t = 0; t < kTicks; ++t) EXPECT_EQ(seen[i][t], (t + 1) * kTick);
  }
}

TEST(LockstepGate, RealtimePacesTheWallClock) {
  LockstepGate gate({ClockMode::kRealtime, 2.0, 1000ms});
  auto t0 = std::chrono::steady_clock::now();
  gate.release_tick(0);
  gate.release_tick(from_seconds(0.4));  // 0.4 sim s at 2x = 0.2 wall s
  auto dt = std::chrono::steady_clock::now() - t0;
  // A lower bound only: a loaded machine may take any longer, so an upper bound would flake.
  EXPECT_GE(dt, 190ms);
}

TEST(LockstepGate, RejectsNonPositiveRtf) {
  EXPECT_THROW(LockstepGate({ClockMode::kRealtime, 0.0, 1000ms}), std::invalid_argument);
}

}  // namespace
}  // namespace garcia
