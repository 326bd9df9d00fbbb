// The one-shot TCP server: messages read to EOF in accept order, a burst of finished
// connections read and closed as they are accepted (no descriptor kept, nothing added to the
// epoll set), a connection whose sender has not finished kept until it does. Loopback, ports
// 27300-27309.
#include "net/tcp_server.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "core/process_stats.h"
#include "net/address.h"
#include "net/fd.h"
#include "net/tcp_client.h"

namespace garcia::net {
namespace {

using Clock = TcpServer::Clock;

std::uint32_t ip(const char* text) {
  return *parse_ipv4(text);
}

// Polls until `n` messages have ended or 5 s pass.
std::vector<TcpMessage> read_n(TcpServer& server, std::size_t n) {
  std::vector<TcpMessage> all;
  const auto end = Clock::now() + std::chrono::seconds(5);
  while (all.size() < n && Clock::now() < end) {
    for (TcpMessage& m : server.poll(Clock::now())) all.push_back(std::move(m));
    if (all.size() < n) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return all;
}

TEST(TcpServer, ABurstOfFinishedConnectionsIsReadInAcceptOrderHoldingNoDescriptor) {
  Fd epoll(::epoll_create1(EPOLL_CLOEXEC));
  TcpServer::Options one_at_a_time;
  one_at_a_time.max_connections = 1;  // at most one connection open while reading
  TcpServer server(ip("127.0.0.10"), 27300, epoll.get(), one_at_a_time);
  TcpClientOptions client;
  constexpr int kSent = 60;
  for (int i = 0; i < kSent; ++i) {  // every sender has written and closed before any read
    const TcpSendOutcome o = tcp_send_one_shot(ip("127.0.0.11"), ip("127.0.0.10"), 27300,
                                               "Q|127.0.0.11|WHAT|" + std::to_string(i), client);
    ASSERT_TRUE(o.sent) << o.error;
  }
  const int before = open_fds();
  // One poll reads the whole burst: each connection is read and closed as it is accepted.
  const std::vector<TcpMessage> got = server.poll(Clock::now());
  EXPECT_EQ(open_fds(), before) << "each accepted connection was closed once read";
  EXPECT_EQ(server.open_connections(), 0u);
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kSent));
  for (int i = 0; i < kSent; ++i) {
    const TcpMessage& m = got[static_cast<std::size_t>(i)];
    EXPECT_EQ(m.bytes, "Q|127.0.0.11|WHAT|" + std::to_string(i));
    EXPECT_EQ(m.peer, ip("127.0.0.11"));
    EXPECT_EQ(m.peer_seq, static_cast<std::uint64_t>(i));
    EXPECT_TRUE(m.error.empty()) << m.error;
  }
}

TEST(TcpServer, AConnectionStillBeingWrittenIsKeptUntilItsEnd) {
  Fd epoll(::epoll_create1(EPOLL_CLOEXEC));
  TcpServer server(ip("127.0.0.10"), 27301, epoll.get(), {});
  Fd s(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0));
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(27301);
  to.sin_addr.s_addr = htonl(ip("127.0.0.10"));
  ASSERT_EQ(::connect(s.get(), reinterpret_cast<sockaddr*>(&to), sizeof to), 0);
  ASSERT_EQ(::send(s.get(), "Q|127.0.0.1", 11, 0), 11);
  // Accepted, half read, no EOF yet: kept open and watched.
  std::vector<TcpMessage> got;
  for (int i = 0; i < 100 && server.open_connections() == 0; ++i) {
    got = server.poll(Clock::now());
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_TRUE(got.empty());
  ASSERT_EQ(server.open_connections(), 1u);
  epoll_event ev{};
  EXPECT_EQ(::epoll_wait(epoll.get(), &ev, 1, 0), 0) << "nothing more to read yet";
  ASSERT_EQ(::send(s.get(), "|WHERE", 6, 0), 6);
  s = Fd();  // EOF
  got = read_n(server, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].bytes, "Q|127.0.0.1|WHERE");
  EXPECT_EQ(server.open_connections(), 0u);
}

}  // namespace
}  // namespace garcia::net
