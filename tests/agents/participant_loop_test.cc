// ParticipantLoop over real loopback sockets and the real lockstep gate, with a scripted
// Participant (no physics): bulk-synchronous delivery, exceptions caught at the thread
// boundary, the endpoint closed on exit. Ports 21200-21209, addresses 127.0.20.x.
#include "agents/participant_loop.h"

#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/sim_clock.h"
#include "net/directory.h"
#include "../test_watchdog.h"

namespace garcia::agents {
namespace {

constexpr SimNanos kTick = 10'000'000;  // 10 ms, the World's control tick

// Records what it is handed; throws on WHAT; answers WHERE with a LOC by TCP.
class ScriptedCore final : public Participant {
 public:
  struct Seen {
    std::string type;  // message type name (for a failure: what was thrown)
    SimNanos at = 0;   // the `now` it was handed over with
  };
  void start(SimNanos) override {}
  void on_message(const net::Message& m, net::Transport, SimNanos now) override {
    seen.push_back({net::type_name(m.body), now});
    if (std::holds_alternative<net::QueryWhat>(m.body)) throw std::runtime_error("boom");
    if (std::holds_alternative<net::QueryWhere>(m.body)) {
      outbox.push_back(Outgoing{net::Transport::kTcp, m.sender,
                                net::Message{self, net::QueryLoc{{1, 2}, net::Dir::kN}}});
    }
  }
  void on_tick(SimNanos) override { ++ticks; }
  std::vector<Outgoing> take_outbox() override {
    std::vector<Outgoing> out;
    out.swap(outbox);
    return out;
  }
  net::ParseContext parse_context() const override { return {}; }
  bool finished() const override { return quit; }
  void on_failure(const std::string& what, SimNanos now) noexcept override {
    failures.push_back({what, now});
  }

  std::string self;
  std::vector<Seen> seen;
  std::vector<Seen> failures;  // on_failure calls
  std::vector<Outgoing> outbox;
  int ticks = 0;
  bool quit = false;
};

// A lockstep rig: a gate, a directory, a clock driven by the test thread, one loop with a
// ScriptedCore at 127.0.20.10 and a bare test endpoint at 127.0.20.20.
struct Rig {
  explicit Rig(std::uint16_t udp, std::uint16_t tcp) : gate(options()), directory(&gate) {
    core.self = "127.0.20.10";
    net::EndpointServices services{&directory, nullptr, &clock};
    net::EndpointConfig e;
    e.address = core.self;
    e.udp_port = udp;
    e.tcp_port = tcp;
    LoopOptions lo;
    lo.name = "scripted";
    lo.now = [this] { return clock.now(); };
    lo.gate = &gate;
    loop = std::make_unique<ParticipantLoop>(core, mutex,
                                             std::make_unique<net::Endpoint>(e, services), lo);
    net::EndpointConfig t = e;
    t.address = "127.0.20.20";
    peer = std::make_unique<net::Endpoint>(t, services);
    loop->start();
  }
  ~Rig() {
    gate.shutdown();
    loop->stop();
  }
  static LockstepGate::Options options() {
    LockstepGate::Options o;
    o.watchdog = kTestWatchdog;  // never forced on a loaded machine
    return o;
  }
  // One control tick, as the World does it: wait for quiescence, advance, release.
  void tick() {
    ASSERT_TRUE(gate.await_quiescence());
    clock.advance_to(clock.now() + kTick);
    gate.release_tick(clock.now());
  }
  // What reaches the peer, waiting (wall time, bounded) until `n` messages came; each is
  // marked handled so the clock may advance.
  std::vector<net::Incoming> peer_receives(std::size_t n) {
    std::vector<net::Incoming> got;
    for (int i = 0; i < 2500 && got.size() < n; ++i) {
      std::vector<net::Incoming> in = peer->drain(clock.now());
      peer->mark_handled(in);
      got.insert(got.end(), in.begin(), in.end());
      if (got.size() < n) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return got;
  }
  // Copies of the core's records, taken under its mutex.
  std::vector<ScriptedCore::Seen> seen() {
    std::lock_guard<std::mutex> lock(mutex);
    return core.seen;
  }
  std::vector<ScriptedCore::Seen> failures() {
    std::lock_guard<std::mutex> lock(mutex);
    return core.failures;
  }

  LockstepGate gate;
  net::InProcessDirectory directory;
  SimClock clock;
  std::mutex mutex;
  ScriptedCore core;
  std::unique_ptr<ParticipantLoop> loop;
  std::unique_ptr<net::Endpoint> peer;
};

TEST(ParticipantLoop, MessageOfTickTIsHandedOverAtTickTPlusOne) {
  Rig rig(21200, 21201);
  rig.tick();  // t = 10 ms
  ASSERT_TRUE(rig.peer->send_tcp(rig.core.self, net::Body{net::QueryWhere{}}).ok);
  rig.tick();  // t = 20 ms: the WHERE, sent during tick 1, is handed over now
  const std::vector<net::Incoming> in = rig.peer_receives(1);
  ASSERT_EQ(in.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<net::QueryLoc>(in[0].message.body));
  rig.tick();
  const auto seen = rig.seen();
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].type, "WHERE");
  EXPECT_EQ(seen[0].at, 2 * kTick);
  EXPECT_EQ(rig.gate.stats().watchdog_fires, 0u);
}

TEST(ParticipantLoop, AnExceptionFromTheCoreEndsTheRoundNotTheThread) {
  Rig rig(21202, 21203);
  rig.tick();
  ASSERT_TRUE(rig.peer->send_tcp(rig.core.self, net::Body{net::QueryWhat{}}).ok);
  rig.tick();  // WHAT handed over: the core throws
  ASSERT_TRUE(rig.peer->send_tcp(rig.core.self, net::Body{net::QueryWhere{}}).ok);
  rig.tick();  // the thread is still there: WHERE is handed over and answered
  EXPECT_EQ(rig.peer_receives(1).size(), 1u);
  rig.tick();
  const auto failures = rig.failures();
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0].type, "boom");
  EXPECT_EQ(failures[0].at, 2 * kTick);
  EXPECT_EQ(rig.loop->failures(), 1u);
  EXPECT_FALSE(rig.loop->finished());
  const auto seen = rig.seen();
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[1].type, "WHERE");
}

TEST(ParticipantLoop, ClosesItsEndpointAndLeavesTheGateWhenTheCoreFinishes) {
  Rig rig(21204, 21205);
  rig.tick();
  {
    std::lock_guard<std::mutex> lock(rig.mutex);
    rig.core.quit = true;
  }
  rig.loop->wake();
  for (int i = 0; i < 500 && !rig.loop->finished(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(rig.loop->finished());
  // Nobody listens at its address any more, and the clock does not wait for it.
  EXPECT_FALSE(rig.directory.has_tcp(net::parse_ipv4(rig.core.self).value(), 21205));
  EXPECT_FALSE(rig.peer->send_tcp(rig.core.self, net::Body{net::QueryWhere{}}).ok);
  rig.tick();
  rig.tick();
  EXPECT_EQ(rig.gate.stats().watchdog_fires, 0u);
}

}  // namespace
}  // namespace garcia::agents
