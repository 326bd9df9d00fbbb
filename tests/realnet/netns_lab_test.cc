// The namespace lab itself: broadcast and TCP across the bridge, and cleanup. Needs root; a
// machine that refuses namespaces fails these tests with the reason (never a silent skip).
#include "netns_lab.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <memory>
#include <optional>
#include <string>

#include "raw_wire.h"
#include "realnet_paths.h"

namespace realnet {
namespace {

std::unique_ptr<NetnsLab> make_lab(const std::string& tag, int subnet) {
  return std::make_unique<NetnsLab>(tag, subnet, lab_log_dir(tag));
}

std::string namespaces_now() {
  std::string out;
  FILE* p = popen("ip netns list", "r");
  char buf[256];
  while (p && fgets(buf, sizeof buf, p)) out += buf;
  if (p) pclose(p);
  return out;
}

TEST(NetnsLabTest, BroadcastOnTheBridgeReachesEverySocketBoundToTheAnyAddress) {
  std::unique_ptr<NetnsLab> lab;
  try {
    lab = make_lab("bcast", 1);
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  lab->add_node("host", {2});
  lab->add_node("sim", {10, 11, 12});
  lab->add_node("robot", {20});
  // Three robots in "sim" share 0.0.0.0:8025 (SO_REUSEADDR), one in "robot", the host's own.
  std::vector<std::pair<std::string, Fd>> listeners;
  for (const char* role : {"host", "sim", "sim", "sim", "robot"}) {
    lab->within(role, [&] { listeners.emplace_back(role, udp_socket("0.0.0.0", 8025)); });
  }
  struct Sender {
    const char* role;
    int host;
  };
  for (const Sender s : {Sender{"sim", 11}, Sender{"host", 2}, Sender{"robot", 20}}) {
    const std::string from = lab->address(s.host);
    const std::string msg = "BEACON|" + from + std::string(1, '\0');
    lab->within(s.role, [&] {
      const Fd out = udp_socket(from, 0);
      udp_send(out, lab->broadcast(), 8025, msg);
    });
    for (const auto& [role, sock] : listeners) {
      const std::optional<Datagram> d = udp_receive(sock, std::chrono::seconds(2));
      ASSERT_TRUE(d.has_value()) << "a socket in '" << role << "' missed the broadcast from "
                                 << from;
      EXPECT_EQ(d->bytes, msg);
      EXPECT_EQ(d->from_ip, from) << "source address of the broadcast";
    }
  }
}

TEST(NetnsLabTest, OneShotTcpCrossesTheBridgeFromTheSendersOwnAddress) {
  std::unique_ptr<NetnsLab> lab;
  try {
    lab = make_lab("tcp", 2);
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  lab->add_node("host", {2});
  lab->add_node("sim", {10, 11});
  Fd listener;
  lab->within("host", [&] { listener = tcp_listen(lab->address(2), 8100); });
  std::string error = "not sent";
  lab->within("sim", [&] {
    error = tcp_send_once(lab->address(11), lab->address(2), 8100, "Q|10.77.2.11|WHERE",
                          Clock::now() + std::chrono::seconds(2));
  });
  ASSERT_EQ(error, "");
  std::string peer;
  const auto got = tcp_accept_read(listener, std::chrono::seconds(2), &peer);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(*got, "Q|10.77.2.11|WHERE");
  EXPECT_EQ(peer, lab->address(11));
}

TEST(NetnsLabTest, DestructionStopsProcessesAndRemovesEveryNamespace) {
  std::string prefix;
  pid_t child = -1;
  {
    std::unique_ptr<NetnsLab> lab;
    try {
      lab = make_lab("cleanup", 3);
    } catch (const std::exception& e) {
      FAIL() << e.what();
    }
    lab->add_node("robot", {20});
    prefix = lab->netns("robot");
    prefix = prefix.substr(0, prefix.rfind('-'));
    LabProcess p = lab->spawn("robot", "sleeper", {"sleep", "600"});
    child = p.pid;
    EXPECT_TRUE(lab->running(p));
    EXPECT_NE(namespaces_now().find(prefix + "-robot"), std::string::npos);
    EXPECT_NE(namespaces_now().find(prefix + "-br"), std::string::npos);
  }
  EXPECT_EQ(namespaces_now().find(prefix), std::string::npos) << namespaces_now();
  EXPECT_NE(kill(child, 0), 0) << "the sleeper outlived its lab";
}

TEST(NetnsLabTest, NodesAreIsolatedFromTheMachinesInterfaces) {
  std::unique_ptr<NetnsLab> lab;
  try {
    lab = make_lab("isolated", 4);
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  lab->add_node("robot", {20});
  // Only lo and eth0 inside; no default route, so nothing leaves the bridge.
  EXPECT_EQ(
      lab->sh("robot", "test \"$(ls /sys/class/net | sort | tr \"\\n\" \" \")\" = \"eth0 lo \""),
      0);
  EXPECT_NE(lab->sh("robot", "ip route show default | grep -q ."), 0);
}

}  // namespace
}  // namespace realnet
