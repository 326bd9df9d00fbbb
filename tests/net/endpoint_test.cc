// Tests of src/net/endpoint.* over real loopback sockets: broadcast fan-out, all-to-all TCP,
// rejection of bad input, read timeouts and the tap. Ports: 20000-20499, a block per TEST.
#include "net/endpoint.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <thread>

#include "net_test_util.h"

namespace garcia::net {
namespace {

using testing::loopback_config;
using testing::poll_until;

TEST(Endpoint, LoopbackBroadcastReachesFiftyListeners) {
  constexpr int kListeners = 50;
  std::vector<std::unique_ptr<Endpoint>> eps;
  for (int i = 0; i <= kListeners; ++i) {
    eps.push_back(std::make_unique<Endpoint>(loopback_config(i, 20000, 20001)));
  }
  ASSERT_TRUE(eps[0]->broadcast(Beacon{ControlLoc{{3, 4}, Dir::kN}}).ok);
  std::vector<int> got(eps.size(), 0);
  std::vector<Endpoint*> raw;
  for (auto& e : eps) raw.push_back(e.get());
  bool all = poll_until(
      raw,
      [&](int i) {
        for (const Incoming& m : eps[static_cast<std::size_t>(i)]->drain(0)) {
          EXPECT_EQ(m.message.sender, "127.0.0.10");
          EXPECT_EQ(m.transport, Transport::kUdp);
          EXPECT_EQ(m.message.body, Body(Beacon{ControlLoc{{3, 4}, Dir::kN}}));
          ++got[static_cast<std::size_t>(i)];
        }
      },
      [&] {
        for (int i = 1; i <= kListeners; ++i) {
          if (got[static_cast<std::size_t>(i)] == 0) return false;
        }
        return eps[0]->stats().own == 1;
      });
  ASSERT_TRUE(all);
  EXPECT_EQ(got[0], 0) << "the sender drops its own broadcast";
  for (int i = 1; i <= kListeners; ++i) EXPECT_EQ(got[static_cast<std::size_t>(i)], 1) << i;
}

TEST(Endpoint, HundredEndpointsAllToAllTcpDeliverEachExactlyOnce) {
  constexpr int kN = 100;
  std::vector<std::unique_ptr<Endpoint>> eps;
  for (int i = 0; i < kN; ++i) {
    EndpointConfig c = loopback_config(i, 20100, 20101);
    c.open_udp = false;
    eps.push_back(std::make_unique<Endpoint>(c));
  }
  std::vector<std::vector<int>> got(kN, std::vector<int>(kN, 0));
  int total = 0;
  std::vector<Endpoint*> raw;
  for (auto& e : eps) raw.push_back(e.get());
  auto drain = [&](int r) {
    for (const Incoming& m : eps[static_cast<std::size_t>(r)]->drain(0)) {
      const auto& bid = std::get<QueryBid>(m.message.body);
      EXPECT_EQ(bid.round, r);
      EXPECT_EQ(m.message.sender, loopback_robot_address(bid.target));
      EXPECT_EQ(m.transport, Transport::kTcp);
      ++got[static_cast<std::size_t>(r)][static_cast<std::size_t>(bid.target)];
      ++total;
    }
  };
  for (int s = 0; s < kN; ++s) {
    for (int r = 0; r < kN; ++r) {
      if (r == s) continue;
      SendResult res = eps[static_cast<std::size_t>(s)]->send_tcp(loopback_robot_address(r),
                                                                  QueryBid{r, s, 1.0});
      ASSERT_TRUE(res.ok) << res.error;
    }
    // The receivers drain between senders, as their own loops would.
    for (int r = 0; r < kN; ++r) drain(r);
  }
  ASSERT_TRUE(poll_until(raw, drain, [&] { return total >= kN * (kN - 1); }));
  EXPECT_EQ(total, kN * (kN - 1));
  for (int r = 0; r < kN; ++r) {
    for (int s = 0; s < kN; ++s) {
      EXPECT_EQ(got[static_cast<std::size_t>(r)][static_cast<std::size_t>(s)], r == s ? 0 : 1);
    }
  }
}

TEST(Endpoint, BadInputIsRejectedAndTapped) {
  MessageTap tap({"", true});
  EndpointServices services;
  services.tap = &tap;
  EndpointConfig rc = loopback_config(0, 20200, 20201);
  rc.tcp_read_timeout = std::chrono::milliseconds(150);
  Endpoint receiver(rc, services);
  Endpoint sender(loopback_config(1, 20200, 20201), services);
  ASSERT_TRUE(sender.broadcast_raw("CONTROL|127.0.0.11|MAP|x|y").ok);
  ASSERT_TRUE(sender.broadcast_raw("HELLO|127.0.0.11").ok);
  ASSERT_TRUE(sender.send_tcp_raw("127.0.0.10", 20201, "Q|127.0.0.11|PREF|2|nan|t0|1|t1").ok);
  // Over 512 bytes: refused by the sender, and cut by the receiver when sent raw by others.
  EXPECT_FALSE(sender.send_tcp_raw("127.0.0.10", 20201, std::string(600, 'Q')).ok);
  {
    int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(20201);
    a.sin_addr.s_addr = htonl(0x7f00000a);
    ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    std::string big(700, 'A');
    ASSERT_EQ(::send(fd, big.data(), big.size(), 0), 700);
    ::close(fd);
  }
  // A slow peer that never closes: cut by the read timeout without blocking anything.
  int slow = ::socket(AF_INET, SOCK_STREAM, 0);
  {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(20201);
    a.sin_addr.s_addr = htonl(0x7f00000a);
    ASSERT_EQ(::connect(slow, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    ASSERT_EQ(::send(slow, "Q|1.2.3.4|WH", 12, 0), 12);
  }
  ASSERT_TRUE(sender.send_tcp("127.0.0.10", 20201, QueryWhere{}).ok);  // a good one in between
  std::vector<Incoming> good;
  ASSERT_TRUE(poll_until(
      {&receiver},
      [&](int) {
        for (Incoming& m : receiver.drain(0)) good.push_back(std::move(m));
      },
      [&] { return receiver.stats().rejected >= 4 && receiver.stats().ignored >= 1; }));
  ::close(slow);
  ASSERT_EQ(good.size(), 1u);
  EXPECT_EQ(good[0].message.body, Body(QueryWhere{}));
  EndpointStats st = receiver.stats();
  EXPECT_EQ(st.rejected, 4u);
  EXPECT_EQ(st.ignored, 1u);
  std::set<std::string> reasons;
  for (const TapRecord& r : tap.records()) {
    if (r.at == "127.0.0.10" && r.verdict == Verdict::kRejected) reasons.insert(r.reason);
  }
  ASSERT_EQ(reasons.size(), 4u);
  auto has = [&](const char* w) {
    for (const auto& r : reasons) {
      if (r.find(w) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("rows"));
  EXPECT_TRUE(has("finite"));
  EXPECT_TRUE(has("longer than 512"));
  EXPECT_TRUE(has("read timeout"));
  TapCounters c = tap.counters();
  EXPECT_EQ(c.by_verdict["send_failed"].messages, 1u);
  EXPECT_EQ(c.by_verdict["ignored"].messages, 1u);
  EXPECT_EQ(c.by_type["Q.WHERE"].messages, 1u);
}

TEST(Endpoint, TapWritesJsonLines) {
  std::string path = std::string(GARCIA_BINARY_DIR) + "/net_tap_test.jsonl";
  {
    MessageTap tap({path, false});
    EndpointServices services;
    services.tap = &tap;
    Endpoint a(loopback_config(0, 20300, 20301), services);
    Endpoint b(loopback_config(1, 20300, 20301), services);
    ASSERT_TRUE(a.broadcast(ControlBegin{}).ok);
    ASSERT_TRUE(poll_until(
        {&b}, [&](int) { b.mark_handled(b.drain(from_seconds(1.5))); },
        [&] { return b.stats().received == 1; }));
    tap.flush();
  }
  std::ifstream in(path);
  std::string line;
  int sent = 0, received = 0;
  while (std::getline(in, line)) {
    nlohmann::json j = nlohmann::json::parse(line);
    if (j["verdict"] == "sent") {
      ++sent;
      EXPECT_EQ(j["dst"], "127.255.255.255");
      EXPECT_EQ(j["type"], "CONTROL.BEGIN");
    }
    if (j["verdict"] == "received") {
      ++received;
      EXPECT_EQ(j["at"], "127.0.0.11");
      EXPECT_EQ(j["src"], "127.0.0.10");
      EXPECT_EQ(j["transport"], "udp");
      EXPECT_DOUBLE_EQ(j["sim_s"].get<double>(), 1.5);
      EXPECT_EQ(j["bytes"], std::string("CONTROL|127.0.0.10|BEGIN").size());
    }
  }
  EXPECT_EQ(sent, 1);
  EXPECT_EQ(received, 1);
}

TEST(Endpoint, BadConfigurationThrows) {
  EndpointConfig c = loopback_config(0, 20400, 20401);
  c.address = "robot-one";
  EXPECT_THROW(Endpoint{c}, std::invalid_argument);
  c = loopback_config(0, 20400, 20401);
  c.faults.all.udp_drop = 1.5;
  EXPECT_THROW(Endpoint{c}, std::invalid_argument);
  c = loopback_config(0, 20400, 20401);
  c.address = "10.255.255.1";  // not a local address: cannot listen there
  EXPECT_THROW(Endpoint{c}, std::runtime_error);
  EXPECT_THROW(loopback_robot_address(245), std::invalid_argument);
  EXPECT_EQ(loopback_robot_address(0), "127.0.0.10");
}

}  // namespace
}  // namespace garcia::net
