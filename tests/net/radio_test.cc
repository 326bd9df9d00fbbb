// Tests of src/net/radio*: the link models against their formulas (log-distance path loss,
// QPSK bit errors, packet errors, shadowing), the presets against the simulators' defaults they
// reproduce, range, walls, capacity, and the radio on real loopback sockets (a UDP broadcast
// reaches only the receivers in range; a TCP one-shot out of range fails without connecting).
// Ports: 36000-36099.
#include "net/radio.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "net/endpoint.h"
#include "net_test_util.h"

namespace garcia::net {
namespace {

using testing::loopback_config;
using testing::poll_until;

// Fixed positions by address.
class FixedPositions : public PositionSource {
 public:
  void place(const std::string& address, double x, double y) { at_[*parse_ipv4(address)] = {x, y}; }
  std::optional<RadioPoint> position(std::uint32_t a) const override {
    const auto it = at_.find(a);
    if (it == at_.end()) return std::nullopt;
    return it->second;
  }

 private:
  std::map<std::uint32_t, RadioPoint> at_;
};

// One wall along x = 0 from y = -1 to y = 1.
class OneWall : public SightLine {
 public:
  bool blocked(RadioPoint a, RadioPoint b) const override {
    if ((a.x < 0) == (b.x < 0)) return false;
    const double t = a.x / (a.x - b.x);
    const double y = a.y + t * (b.y - a.y);
    return y >= -1 && y <= 1;
  }
};

std::uint32_t ip(const char* s) {
  return *parse_ipv4(s);
}

TEST(RadioModel, LogDistanceIsThePathLossFormula) {
  RadioConfig c = *radio_preset("wifi");
  // P(d) = 27 - (40 + 10 * 2.5 * log10(d)) dBm
  EXPECT_DOUBLE_EQ(mean_received_dbm(c, 1), -13);
  EXPECT_DOUBLE_EQ(mean_received_dbm(c, 10), -38);
  EXPECT_NEAR(mean_received_dbm(c, 50), 27 - (40 + 25 * std::log10(50.0)), 1e-12);
  EXPECT_DOUBLE_EQ(mean_received_dbm(c, 0.2), -13) << "closer than d0 counts as d0";
  c.d0_m = 2;
  c.l0_db = 30;
  c.exponent = 3;
  EXPECT_NEAR(mean_received_dbm(c, 20), 27 - (30 + 30 * std::log10(10.0)), 1e-12);
}

TEST(RadioModel, BitAndPacketErrorsFollowQpskOverTheNoiseFloor) {
  const RadioConfig c = *radio_preset("wifi");
  for (double rx : {-95.0, -90.0, -87.0, -85.0, -80.0}) {
    const double snr = std::pow(10.0, (rx - -90.0) / 10.0);  // linear P / N
    const double ber = std::erfc(std::sqrt(snr));
    EXPECT_NEAR(bit_error_rate(c, rx), ber, 1e-12) << rx;
    // gz-sim RFComms counts the BER once per byte of the message
    EXPECT_NEAR(packet_error_rate(c, rx, 100), 1 - std::pow(1 - ber, 100), 1e-9) << rx;
    RadioConfig bits = c;
    bits.per_byte = false;
    EXPECT_NEAR(packet_error_rate(bits, rx, 100), 1 - std::pow(1 - ber, 800), 1e-9) << rx;
  }
  EXPECT_LT(packet_error_rate(c, -38, 500), 1e-12) << "10 m from a 27 dBm transmitter: clean";
}

TEST(RadioModel, PresetsReproduceTheSimulatorsDefaults) {
  const RadioConfig w = *radio_preset("wifi");  // gz-sim RFComms
  EXPECT_EQ(w.model, RadioModel::kLogDistance);
  EXPECT_EQ(w.range_m, 50);
  EXPECT_EQ(w.exponent, 2.5);
  EXPECT_EQ(w.l0_db, 40);
  EXPECT_DOUBLE_EQ(w.sigma_db * w.sigma_db, 10) << "RFComms' sigma 10 is its normal's variance";
  EXPECT_EQ(w.tx_power_dbm, 27);
  EXPECT_EQ(w.noise_floor_dbm, -90);
  EXPECT_EQ(w.capacity_bps, 54e6);
  EXPECT_FALSE(w.walls) << "RFComms has no occlusion";
  const RadioConfig r = *radio_preset("range-and-bearing");  // ARGoS foot-bot
  EXPECT_EQ(r.model, RadioModel::kDisc);
  EXPECT_EQ(r.range_m, 3);
  EXPECT_TRUE(r.walls) << "ARGoS checks occlusion by default";
  EXPECT_EQ(r.drop_prob, 0);
  EXPECT_FALSE(radio_preset("bluetooth"));
  EXPECT_FALSE(radio_active(RadioConfig{}));
}

TEST(RadioModel, BadConfigurationsAreRefusedByName) {
  RadioConfig c;
  c.model = RadioModel::kDisc;
  EXPECT_THROW(check_radio_config(c), std::invalid_argument) << "a disc needs a range";
  c.range_m = -1;
  EXPECT_THROW(check_radio_config(c), std::invalid_argument);
  c.range_m = 3;
  c.drop_prob = 1.5;
  try {
    check_radio_config(c);
    FAIL() << "drop_prob 1.5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("drop_prob"), std::string::npos) << e.what();
  }
  c.drop_prob = 0;
  c.d0_m = 0;
  EXPECT_THROW(check_radio_config(c), std::invalid_argument);
  c.d0_m = 1;
  c.sigma_db = NAN;
  EXPECT_THROW(check_radio_config(c), std::invalid_argument);
}

TEST(Radio, DiscDeliversWithinRangeNeverBeyondAndLeavesUnknownNodesAlone) {
  FixedPositions pos;
  pos.place("127.0.0.10", 0, 0);
  pos.place("127.0.0.11", 3, 0);
  pos.place("127.0.0.12", 2.2, 2.2);  // 3.11 m from .10
  RadioConfig c;
  c.model = RadioModel::kDisc;
  c.range_m = 3;
  const Radio radio(c, &pos, nullptr);
  for (std::uint64_t k = 0; k < 100; ++k) {
    EXPECT_EQ(radio.link(ip("127.0.0.10"), ip("127.0.0.11"), Transport::kUdp, k, 50),
              RadioLoss::kNone);
    EXPECT_EQ(radio.link(ip("127.0.0.10"), ip("127.0.0.12"), Transport::kTcp, k, 50),
              RadioLoss::kOutOfRange);
    EXPECT_EQ(radio.link(ip("127.0.0.12"), ip("127.0.0.10"), Transport::kUdp, k, 50),
              RadioLoss::kOutOfRange);
    // 127.0.0.99 has no position: a real radio outside the process, not filtered
    EXPECT_EQ(radio.link(ip("127.0.0.99"), ip("127.0.0.10"), Transport::kUdp, k, 50),
              RadioLoss::kNone);
  }
  EXPECT_STREQ(radio_loss_name(RadioLoss::kOutOfRange), "out of range");
}

TEST(Radio, WallsBlockOnlyTheLinksThatCrossThem) {
  FixedPositions pos;
  pos.place("127.0.0.10", -1, 0);
  pos.place("127.0.0.11", 1, 0);    // across the wall
  pos.place("127.0.0.12", 1, 3);    // across x = 0, but past the wall's end
  pos.place("127.0.0.13", -1, -2);  // same side
  OneWall wall;
  RadioConfig c;
  c.walls = true;  // a perfect radio otherwise
  const Radio radio(c, &pos, &wall);
  EXPECT_TRUE(radio.active());
  EXPECT_EQ(radio.link(ip("127.0.0.10"), ip("127.0.0.11"), Transport::kUdp, 0, 10),
            RadioLoss::kBlocked);
  EXPECT_EQ(radio.link(ip("127.0.0.10"), ip("127.0.0.12"), Transport::kUdp, 0, 10),
            RadioLoss::kNone);
  EXPECT_EQ(radio.link(ip("127.0.0.10"), ip("127.0.0.13"), Transport::kUdp, 0, 10),
            RadioLoss::kNone);
  c.walls = false;
  const Radio open(c, &pos, nullptr);
  EXPECT_FALSE(open.active());
  EXPECT_EQ(open.link(ip("127.0.0.10"), ip("127.0.0.11"), Transport::kUdp, 0, 10),
            RadioLoss::kNone);
}

// Without shadowing, the fraction lost at distance d is the packet error rate at P(d).
TEST(Radio, LogDistanceLossWithoutShadowingIsThePacketErrorRate) {
  RadioConfig c = *radio_preset("wifi");
  c.sigma_db = 0;
  c.tx_power_dbm = -40;  // weak enough that metres matter: P(d) near the noise floor
  FixedPositions pos;
  pos.place("127.0.0.10", 0, 0);
  const Radio radio(c, &pos, nullptr);
  for (double d : {1.4, 1.6, 1.8}) {
    pos.place("127.0.0.11", d, 0);
    const double per = packet_error_rate(c, mean_received_dbm(c, d), 40);
    int lost = 0;
    constexpr int kN = 20000;
    for (int k = 0; k < kN; ++k) {
      lost += radio.link(ip("127.0.0.10"), ip("127.0.0.11"), Transport::kUdp,
                         static_cast<std::uint64_t>(k), 40) == RadioLoss::kFaded;
    }
    EXPECT_NEAR(lost / double(kN), per, 0.015) << d << " m (PER " << per << ")";
    EXPECT_GT(per, 0.02) << "the test must be on the curve's slope";
    EXPECT_LT(per, 0.98);
  }
}

// With shadowing the loss is the packet error rate averaged over P(d) + N(0, sigma).
TEST(Radio, LogDistanceShadowingIsGaussianInDecibels) {
  RadioConfig c = *radio_preset("wifi");
  c.tx_power_dbm = -40;
  c.sigma_db = 4;
  FixedPositions pos;
  pos.place("127.0.0.10", 0, 0);
  pos.place("127.0.0.11", 2.0, 0);
  const Radio radio(c, &pos, nullptr);
  const double mean = mean_received_dbm(c, 2.0);
  double expected = 0;  // E[PER(mean + sigma Z)], midpoint rule over +-8 sigma
  constexpr int kSteps = 4000;
  for (int i = 0; i < kSteps; ++i) {
    const double z = -8 + 16 * (i + 0.5) / kSteps;
    const double w = std::exp(-z * z / 2) / std::sqrt(2 * std::numbers::pi) * 16 / kSteps;
    expected += w * packet_error_rate(c, mean + c.sigma_db * z, 40);
  }
  const double flat = packet_error_rate(c, mean, 40);
  ASSERT_GT(std::abs(expected - flat), 0.03) << "shadowing must change the loss here";
  int lost = 0;
  constexpr int kN = 40000;
  for (int k = 0; k < kN; ++k) {
    lost += radio.link(ip("127.0.0.10"), ip("127.0.0.11"), Transport::kUdp,
                       static_cast<std::uint64_t>(k), 40) == RadioLoss::kFaded;
  }
  EXPECT_NEAR(lost / double(kN), expected, 0.012);
  // Every draw is a hash of the message's identity: the same radio decides the same again.
  const Radio again(c, &pos, nullptr);
  for (std::uint64_t k = 0; k < 500; ++k) {
    EXPECT_EQ(radio.link(ip("127.0.0.10"), ip("127.0.0.11"), Transport::kUdp, k, 40),
              again.link(ip("127.0.0.10"), ip("127.0.0.11"), Transport::kUdp, k, 40));
  }
}

TEST(Radio, DropProbabilityLosesThatShareAsFaded) {
  FixedPositions pos;
  pos.place("127.0.0.10", 0, 0);
  pos.place("127.0.0.11", 1, 0);
  RadioConfig c;
  c.model = RadioModel::kDisc;
  c.range_m = 3;
  c.drop_prob = 0.25;
  const Radio radio(c, &pos, nullptr);
  int lost = 0;
  for (std::uint64_t k = 0; k < 20000; ++k) {
    lost += radio.link(ip("127.0.0.10"), ip("127.0.0.11"), Transport::kUdp, k, 10) ==
            RadioLoss::kFaded;
  }
  EXPECT_NEAR(lost / 20000.0, 0.25, 0.015);
}

TEST(RadioWindow, CapacityCountsTheLastSecondOfBits) {
  RadioWindow w;
  const double cap = 8000;  // 1000 bytes per second
  EXPECT_TRUE(w.admit(0, 600, cap));
  EXPECT_TRUE(w.admit(from_seconds(0.5), 400, cap));
  EXPECT_FALSE(w.admit(from_seconds(0.9), 1, cap)) << "1001 bytes in one second";
  EXPECT_TRUE(w.admit(from_seconds(1.0), 600, cap)) << "the first 600 left the window";
  EXPECT_FALSE(w.admit(from_seconds(1.2), 100, cap));
  EXPECT_TRUE(w.admit(from_seconds(1.2), 0, cap));
  EXPECT_TRUE(w.admit(from_seconds(5), 1000, cap));
  EXPECT_TRUE(RadioWindow{}.admit(0, 1 << 20, 0)) << "0: unlimited";
}

// Real sockets: three endpoints on one UDP port, 127.0.0.10 in range of .11 and not of .12.
TEST(RadioEndpoint, BroadcastReachesOnlyReceiversInRangeAndTcpOutOfRangeFails) {
  FixedPositions pos;
  pos.place("127.0.0.10", 0, 0);
  pos.place("127.0.0.11", 2, 0);
  pos.place("127.0.0.12", 0, 4);
  RadioConfig c;
  c.model = RadioModel::kDisc;
  c.range_m = 3;
  const Radio radio(c, &pos, nullptr);
  MessageTap::Options to;
  to.keep_records = true;
  MessageTap tap(to);
  EndpointServices services;
  services.radio = &radio;
  services.tap = &tap;
  Endpoint a(loopback_config(0, 36000, 36001), services);
  Endpoint b(loopback_config(1, 36000, 36001), services);
  Endpoint far(loopback_config(2, 36000, 36001), services);
  ASSERT_TRUE(a.broadcast(Beacon{}).ok);
  ASSERT_TRUE(far.broadcast(Beacon{}).ok);
  std::vector<Incoming> at_a, at_b, at_far;
  ASSERT_TRUE(poll_until(
      {&a, &b, &far},
      [&](int i) {
        Endpoint* e = i == 0 ? &a : i == 1 ? &b : &far;
        for (Incoming& m : e->drain(0)) (i == 0 ? at_a : i == 1 ? at_b : at_far).push_back(m);
      },
      [&] {
        return b.stats().received + b.stats().lost == 2 && far.stats().lost == 1 &&
               a.stats().lost == 1;
      }));
  ASSERT_EQ(at_b.size(), 1u) << "b hears a only";
  EXPECT_EQ(at_b[0].message.sender, "127.0.0.10");
  EXPECT_TRUE(at_far.empty()) << "4 m from a";
  EXPECT_TRUE(at_a.empty()) << "its own beacon, and far's from 4 m";
  EXPECT_EQ(b.stats().lost, 1u) << "far (4.5 m from b) is out of b's range";
  // TCP: a to far cannot connect; a to b can.
  const SendResult no = a.send_tcp("127.0.0.12", QueryWhere{});
  EXPECT_FALSE(no.ok);
  EXPECT_NE(no.error.find("out of range"), std::string::npos) << no.error;
  EXPECT_EQ(no.attempts, 0) << "no connect was tried";
  ASSERT_TRUE(a.send_tcp("127.0.0.11", QueryWhere{}).ok);
  ASSERT_TRUE(poll_until(
      {&b}, [&](int) { for (Incoming& m : b.drain(0)) at_b.push_back(m); },
      [&] { return at_b.size() == 2; }));
  EXPECT_EQ(at_b[1].transport, Transport::kTcp);
  const TapCounters tc = tap.counters();
  ASSERT_TRUE(tc.lost_by_reason.count("out of range"));
  // UDP a->far, far->a, far->b; TCP a->far
  EXPECT_EQ(tc.lost_by_reason.at("out of range").messages, 4u);
  EXPECT_EQ(tc.by_verdict.at("lost").messages, 4u);
  EXPECT_TRUE(tc.to_json().contains("lost_by_reason"));
  EXPECT_FALSE(TapCounters{}.to_json().contains("lost_by_reason")) << "perfect: as before";
  int lost_records = 0;
  for (const TapRecord& r : tap.records()) {
    if (r.verdict != Verdict::kLost) continue;
    ++lost_records;
    EXPECT_EQ(r.reason, "out of range");
    EXPECT_TRUE(r.src == "127.0.0.10" || r.src == "127.0.0.12") << r.src;
    EXPECT_TRUE(r.type == "BEACON" || r.type == "Q.WHERE") << r.type;
    EXPECT_EQ(MessageTap::to_json(r)["verdict"], "lost");
  }
  EXPECT_EQ(lost_records, 4);
}

// Over capacity the sender's radio loses what it sends, and nothing reaches the receiver.
TEST(RadioEndpoint, OverCapacityMessagesNeverLeave) {
  FixedPositions pos;
  pos.place("127.0.0.10", 0, 0);
  pos.place("127.0.0.11", 1, 0);
  RadioConfig c;
  c.capacity_bps = 8 * 100;  // 100 bytes per second
  const Radio radio(c, &pos, nullptr);
  EndpointServices services;
  services.radio = &radio;
  Endpoint a(loopback_config(0, 36010, 36011), services);
  Endpoint b(loopback_config(1, 36010, 36011), services);
  int sent = 0;
  std::size_t bytes = 0;
  for (int k = 0; k < 20; ++k) {
    const SendResult r = a.broadcast(Beacon{});
    ASSERT_TRUE(r.ok) << "a UDP sender does not see radio loss";
    bytes += r.bytes;
    if (bytes <= 100) ++sent;
  }
  EXPECT_EQ(a.stats().sent_udp, static_cast<std::uint64_t>(sent));
  EXPECT_EQ(a.stats().lost, static_cast<std::uint64_t>(20 - sent));
  EXPECT_GT(a.stats().lost, 0u);
  const SendResult t = a.send_tcp("127.0.0.11", QueryWhere{});
  EXPECT_FALSE(t.ok);
  EXPECT_NE(t.error.find("over capacity"), std::string::npos) << t.error;
  std::size_t got = 0;
  ASSERT_TRUE(poll_until(
      {&b}, [&](int) { got += b.drain(0).size(); },
      [&] { return got == static_cast<std::size_t>(sent); }));
}

}  // namespace
}  // namespace garcia::net
