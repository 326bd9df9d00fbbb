// The TCP connect retry policy as the clock mode sets it (src/net/endpoint.cc): in lockstep a
// refused connect is not retried (no wall-clock backoff inside a tick; the protocol's own
// repeats are the retry); without a lockstep gate the client's attempts apply. Ports
// 20700-20711, addresses 127.0.0.70-79.
#include <gtest/gtest.h>

#include "core/lockstep_gate.h"
#include "core/sim_clock.h"
#include "net/directory.h"
#include "net/endpoint.h"

namespace garcia::net {
namespace {

EndpointConfig config(const std::string& address, std::uint16_t udp, std::uint16_t tcp) {
  EndpointConfig e;
  e.address = address;
  e.udp_port = udp;
  e.tcp_port = tcp;
  e.tcp_client.connect_attempts = 3;
  return e;
}

TEST(EndpointRetry, LockstepMakesOneConnectAttemptToAnAddressWithNoListener) {
  LockstepGate::Options o;
  o.mode = ClockMode::kLockstep;
  LockstepGate gate(o);
  InProcessDirectory directory(&gate);
  SimClock clock;
  Endpoint e(config("127.0.0.70", 20700, 20701), {&directory, nullptr, &clock});
  const SendResult r = e.send_tcp("127.0.0.71", Body{QueryWhere{}});  // nobody there
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.attempts, 1);
  EXPECT_EQ(gate.stats().in_flight, 0) << "a message that never left is not counted";
  gate.shutdown();
}

TEST(EndpointRetry, RealtimeKeepsTheClientsAttempts) {
  LockstepGate::Options o;
  o.mode = ClockMode::kRealtime;
  LockstepGate gate(o);
  InProcessDirectory directory(&gate);
  SimClock clock;
  Endpoint e(config("127.0.0.72", 20702, 20703), {&directory, nullptr, &clock});
  const SendResult r = e.send_tcp("127.0.0.73", Body{QueryWhere{}});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.attempts, 3);
  gate.shutdown();
}

TEST(EndpointRetry, NoGateKeepsTheClientsAttempts) {
  Endpoint e(config("127.0.0.74", 20704, 20705));
  const SendResult r = e.send_tcp("127.0.0.75", Body{QueryWhere{}});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.attempts, 3);
}

}  // namespace
}  // namespace garcia::net
