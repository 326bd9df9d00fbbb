// An oversize UDP datagram (> 512 bytes, the thesis's buffer) sent to an Endpoint from a plain
// socket: rejected with a reason naming its size, counted, tapped, and the endpoint keeps
// receiving; a PREF over the limit travels in parts. Loopback, ports 20800-20805.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "net/codec.h"
#include "net/endpoint.h"
#include "net/tap.h"
#include "net_test_util.h"

namespace garcia::net {
namespace {

// Sends `bytes` as one datagram from 127.0.0.12 to 127.0.0.10:port.
void send_datagram(const std::string& bytes, std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in from{};
  from.sin_family = AF_INET;
  from.sin_addr.s_addr = htonl(0x7f00000c);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&from), sizeof from), 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  to.sin_addr.s_addr = htonl(0x7f00000a);
  ASSERT_EQ(
      ::sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
      static_cast<ssize_t>(bytes.size()));
  ::close(fd);
}

TEST(EndpointOversize, OversizeDatagramsAreRejectedCountedAndTheEndpointKeepsWorking) {
  MessageTap tap({"", true});
  EndpointServices services;
  services.tap = &tap;
  EndpointConfig rc = testing::loopback_config(0, 20800, 20801);
  Endpoint receiver(rc, services);
  const std::string where = format_message({"127.0.0.12", QueryWhere{}});
  // A valid message padded past 512 bytes with trailing fields, a plain 513-byte one, and one
  // bigger than the receive buffer (the kernel truncates it: MSG_TRUNC).
  send_datagram(where + "|" + std::string(600, '0'), 20800);
  send_datagram(std::string(513, 'A'), 20800);
  send_datagram(std::string(5000, 'B'), 20800);
  send_datagram(where, 20800);  // and a good one after them
  std::vector<Incoming> good;
  ASSERT_TRUE(testing::poll_until(
      {&receiver},
      [&](int) {
        for (Incoming& m : receiver.drain(0)) good.push_back(std::move(m));
      },
      [&] { return receiver.stats().rejected >= 3 && !good.empty(); }));
  ASSERT_EQ(good.size(), 1u);
  EXPECT_EQ(good[0].message.body, Body(QueryWhere{}));
  EXPECT_EQ(good[0].message.sender, "127.0.0.12");
  EXPECT_EQ(receiver.stats().rejected, 3u);
  EXPECT_EQ(receiver.stats().received, 1u);
  std::vector<std::string> reasons;
  std::vector<std::size_t> sizes;
  for (const TapRecord& r : tap.records()) {
    if (r.verdict != Verdict::kRejected) continue;
    reasons.push_back(r.reason);
    sizes.push_back(r.bytes);
  }
  ASSERT_EQ(reasons.size(), 3u);
  EXPECT_NE(reasons[0].find("datagram of " + std::to_string(where.size() + 601) +
                            " bytes exceeds the 512-byte limit"),
            std::string::npos)
      << reasons[0];
  EXPECT_NE(reasons[1].find("datagram of 513 bytes exceeds the 512-byte limit"), std::string::npos)
      << reasons[1];
  EXPECT_NE(reasons[2].find("datagram of 5000 bytes exceeds the 512-byte limit"), std::string::npos)
      << reasons[2];
  EXPECT_EQ(sizes[2], 5000u);  // the true size, not the buffer's
  EXPECT_EQ(tap.counters().by_verdict["rejected"].messages, 3u);

  // It keeps working after a second burst too.
  send_datagram(std::string(512 * 3, 'C'), 20800);
  send_datagram(where, 20800);
  ASSERT_TRUE(testing::poll_until(
      {&receiver},
      [&](int) {
        for (Incoming& m : receiver.drain(0)) good.push_back(std::move(m));
      },
      [&] { return good.size() >= 2; }));
  EXPECT_EQ(receiver.stats().rejected, 4u);
}

// A datagram of exactly 512 bytes is within the limit: judged by its content, not its size.
TEST(EndpointOversize, ExactlyFiveHundredTwelveBytesIsNotOversize) {
  MessageTap tap({"", true});
  EndpointServices services;
  services.tap = &tap;
  Endpoint receiver(testing::loopback_config(0, 20802, 20803), services);
  send_datagram(std::string(512, 'A'), 20802);
  ASSERT_TRUE(testing::poll_until(
      {&receiver}, [&](int) { receiver.drain(0); },
      [&] { return receiver.stats().rejected + receiver.stats().ignored >= 1; }));
  for (const TapRecord& r : tap.records()) {
    if (r.verdict == Verdict::kRejected) {
      EXPECT_EQ(r.reason.find("512-byte limit"), std::string::npos) << r.reason;
    }
  }
}

// A PREF of 200 pairs (about 2.6 kB) leaves as PREFC parts over TCP, one connection each, every
// part within 512 bytes, and the receiver delivers one whole PREF, equal to what was sent.
TEST(EndpointOversize, APrefOverTheLimitTravelsInPartsAndArrivesWhole) {
  MessageTap tap({"", true});
  EndpointServices services;
  services.tap = &tap;
  EndpointConfig sc = testing::loopback_config(1, 20804, 20805);
  sc.open_udp = false;
  EndpointConfig rc = testing::loopback_config(0, 20804, 20805);
  rc.open_udp = false;
  Endpoint sender(sc, services);
  Endpoint receiver(rc, services);
  QueryPref pref;
  for (int j = 0; j < 200; ++j) {
    pref.entries.push_back({static_cast<float>(j) + 0.5f, "t" + std::to_string(199 - j), 199 - j});
  }
  const SendResult sent = sender.send_tcp(receiver.address(), pref);
  ASSERT_TRUE(sent.ok) << sent.error;
  const std::size_t parts = sender.stats().sent_tcp;
  EXPECT_GE(parts, 5u);
  std::vector<Incoming> got;
  ASSERT_TRUE(testing::poll_until(
      {&receiver},
      [&](int) {
        for (Incoming& m : receiver.drain(0)) got.push_back(std::move(m));
      },
      [&] { return !got.empty(); }));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].message.body, Body(pref));
  EXPECT_EQ(got[0].message.sender, sender.address());
  EXPECT_EQ(receiver.stats().parts, parts);
  EXPECT_EQ(receiver.stats().reassembled, 1u);
  EXPECT_EQ(receiver.stats().received, 1u);
  std::size_t tapped = 0;
  for (const TapRecord& r : tap.records()) {
    if (r.verdict != Verdict::kSent) continue;
    EXPECT_EQ(r.type, "Q.PREFC");
    EXPECT_LE(r.bytes, kMaxMessageBytes);
    ++tapped;
  }
  EXPECT_EQ(tapped, parts);
}

}  // namespace
}  // namespace garcia::net
