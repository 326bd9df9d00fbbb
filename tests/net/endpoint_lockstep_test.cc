// The in-flight accounting of src/net/endpoint.* against a real LockstepGate: every message
// between in-process endpoints holds the clock until the receiver has handled it.
// Ports: 20500-20599.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "core/lockstep_gate.h"
#include "net/endpoint.h"
#include "net_test_util.h"
#include "../test_watchdog.h"

namespace garcia::net {
namespace {

using testing::loopback_config;
using testing::poll_until;

LockstepGate::Options gate_options() {
  LockstepGate::Options o;
  o.watchdog = kTestWatchdog;  // far beyond any stall of a loaded machine
  return o;
}

TEST(EndpointLockstep, BroadcastCountsEveryInProcessSocketIncludingTheSender) {
  LockstepGate gate(gate_options());
  InProcessDirectory dir(&gate);
  EndpointServices s{&dir, nullptr, nullptr};
  Endpoint a(loopback_config(0, 20500, 20501), s);
  Endpoint b(loopback_config(1, 20500, 20501), s);
  Endpoint c(loopback_config(2, 20500, 20501), s);
  ASSERT_TRUE(a.broadcast(ControlBegin{}).ok);
  EXPECT_EQ(gate.stats().in_flight, 3);
  std::vector<Incoming> got_b, got_c;
  ASSERT_TRUE(poll_until(
      {&a, &b, &c},
      [&](int i) {
        if (i == 0) {
          EXPECT_TRUE(a.drain(0).empty());
        } else {
          for (auto& m : (i == 1 ? b : c).drain(0)) (i == 1 ? got_b : got_c).push_back(m);
        }
      },
      [&] { return a.stats().own == 1 && got_b.size() == 1 && got_c.size() == 1; }));
  EXPECT_EQ(gate.stats().in_flight, 2) << "own copy is handled by the net layer";
  EXPECT_TRUE(got_b[0].counted);
  b.mark_handled(got_b);
  c.mark_handled(got_c[0]);
  EXPECT_EQ(gate.stats().in_flight, 0);

  // Rejected messages are handled by the net layer itself.
  ASSERT_TRUE(a.broadcast_raw("CONTROL|127.0.0.10|MAP|0|0").ok);
  EXPECT_EQ(gate.stats().in_flight, 3);
  ASSERT_TRUE(poll_until(
      {&a, &b, &c},
      [&](int i) {
        EXPECT_TRUE((i == 0 ? a : i == 1 ? b : c).drain(0).empty());
      },
      [&] { return gate.stats().in_flight == 0; }));
  EXPECT_EQ(b.stats().rejected, 1u);
  EXPECT_EQ(c.stats().rejected, 1u);
}

TEST(EndpointLockstep, TcpCountsOneAndAFailedConnectUncounts) {
  LockstepGate gate(gate_options());
  InProcessDirectory dir(&gate);
  EndpointServices s{&dir, nullptr, nullptr};
  EndpointConfig ca = loopback_config(0, 20510, 20511);
  ca.tcp_client.connect_attempts = 3;
  ca.tcp_client.retry_backoff = std::chrono::milliseconds(1);
  Endpoint a(ca, s);
  Endpoint b(loopback_config(1, 20510, 20511), s);
  ASSERT_TRUE(a.send_tcp("127.0.0.11", QueryWhat{}).ok);
  EXPECT_EQ(gate.stats().in_flight, 1);
  std::vector<Incoming> got;
  ASSERT_TRUE(poll_until(
      {&b}, [&](int) { got = b.drain(0); }, [&] { return !got.empty(); }));
  EXPECT_TRUE(got[0].counted);
  EXPECT_EQ(gate.stats().in_flight, 1);
  b.mark_handled(got);
  EXPECT_EQ(gate.stats().in_flight, 0);

  // An in-process address whose server is gone: counted, refused once (lockstep never sleeps
  // on the wall clock for a retry, whatever connect_attempts says), un-counted.
  dir.add(0x7f00000c /* 127.0.0.12 */, 0, 20511);
  SendResult r = a.send_tcp("127.0.0.12", QueryWhat{});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.attempts, 1);
  EXPECT_NE(r.error.find("refused"), std::string::npos) << r.error;
  EXPECT_EQ(gate.stats().in_flight, 0);
  // Outside the process (not in the directory): never counted.
  ASSERT_TRUE(a.send_tcp("127.0.0.11", 20511, QueryWhere{}).ok);
  EXPECT_EQ(gate.stats().in_flight, 1);  // b is in-process
  ASSERT_TRUE(poll_until(
      {&b}, [&](int) { b.mark_handled(b.drain(0)); }, [&] { return gate.stats().in_flight == 0; }));
}

TEST(EndpointLockstep, InFlightMessageHoldsTheClockUntilHandled) {
  LockstepGate gate(gate_options());
  InProcessDirectory dir(&gate);
  EndpointServices s{&dir, nullptr, nullptr};
  Endpoint a(loopback_config(0, 20520, 20521), s);
  Endpoint b(loopback_config(1, 20520, 20521), s);
  LockstepGate::ParticipantId id = gate.join("robot b");
  gate.park(id);
  ASSERT_TRUE(a.send_tcp("127.0.0.11", QueryWhere{}).ok);
  std::atomic<bool> released{false};
  bool result = false;
  std::thread world([&] {
    result = gate.await_quiescence();
    released = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(released.load()) << "the World must wait for the message";
  std::vector<Incoming> got;
  ASSERT_TRUE(poll_until(
      {&b}, [&](int) { got = b.drain(0); }, [&] { return !got.empty(); }));
  EXPECT_FALSE(released.load()) << "received but not yet handled";
  b.mark_handled(got);
  world.join();
  EXPECT_TRUE(result);
  EXPECT_EQ(gate.stats().watchdog_fires, 0u);
  gate.leave(id);
}

TEST(EndpointLockstep, DelayedMessageIsUncountedWhileHeldAndDeliveredWhenDue) {
  LockstepGate gate(gate_options());
  InProcessDirectory dir(&gate);
  EndpointServices s{&dir, nullptr, nullptr};
  Endpoint a(loopback_config(0, 20530, 20531), s);
  EndpointConfig cb = loopback_config(1, 20530, 20531);
  cb.faults.all.delay_s = 0.5;
  Endpoint b(cb, s);
  ASSERT_TRUE(a.send_tcp("127.0.0.11", QueryWhere{}).ok);
  ASSERT_TRUE(poll_until(
      {&b}, [&](int) { EXPECT_TRUE(b.drain(0).empty()); }, [&] { return b.held() == 1; }));
  EXPECT_EQ(gate.stats().in_flight, 0) << "held messages must not stop the clock";
  ASSERT_TRUE(b.next_held_due().has_value());
  EXPECT_EQ(*b.next_held_due(), from_seconds(0.5));
  EXPECT_TRUE(b.drain(from_seconds(0.4)).empty());
  std::vector<Incoming> got = b.drain(from_seconds(0.5));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FALSE(got[0].counted);
  EXPECT_EQ(got[0].delivered_at, from_seconds(0.5));
  b.mark_handled(got);
  EXPECT_EQ(gate.stats().in_flight, 0);
}

TEST(EndpointLockstep, DestructionUncountsUnreadMessages) {
  LockstepGate gate(gate_options());
  InProcessDirectory dir(&gate);
  EndpointServices s{&dir, nullptr, nullptr};
  Endpoint a(loopback_config(0, 20540, 20541), s);
  {
    Endpoint b(loopback_config(1, 20540, 20541), s);
    ASSERT_TRUE(a.send_tcp("127.0.0.11", QueryWhere{}).ok);
    ASSERT_TRUE(a.broadcast(ControlStop{}).ok);
    EXPECT_EQ(gate.stats().in_flight, 3);
    // a reads its own copy; b is destroyed with both of its copies unread.
    poll_until(
        {&a}, [&](int) { a.drain(0); }, [&] { return a.stats().own == 1; });
  }
  EXPECT_EQ(gate.stats().in_flight, 0);
}

}  // namespace
}  // namespace garcia::net
