// `arena rogue`: a rogue robot for the authenticated-control demonstration (docs/security.md,
// scenarios/rogue-robot.json). A program inside the team's subnet, with its own UDP socket and
// TCP client, that speaks as every robot of the team to every other one: it binds the claimed
// robot's address as its source (so the IP allow-list cannot tell) and sends the PREF of a
// robot that costs nothing to reach every target, plus the BID of an auction that claims each
// target at a price no one outbids. Without a team key the robots take its rows for their
// peers' and their assignment is hijacked; with control auth `require` every one is refused.
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/agent_report.h"
#include "cli/commands.h"
#include "net/address.h"
#include "net/address_range.h"
#include "net/tcp_client.h"
#include "net/udp_socket.h"

namespace garcia::cli {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_stop(int) {
  g_stop = 1;
}

struct RogueOptions {
  std::string team = "127.0.0.10-127.0.0.12";       // robot addresses it claims and attacks
  std::string broadcast = net::kLoopbackBroadcast;  // where its BIDs go
  int targets = 4;                                  // PREF / BID over t0..t(targets-1)
  int udp_port = net::kDefaultUdpPort;              // the team's UDP port
  int tcp_port = net::kDefaultTcpPort;              // the team's TCP port
  int period_ms = 20;                               // wall time between volleys
  double for_s = 60;                                // wall seconds to keep at it
  std::string report;                               // JSON counts; empty = none
};

// A PREF claiming cost 0 for every target, as robot `as` would send it.
std::string forged_pref(const std::string& as, int targets) {
  std::string s = "Q|" + as + "|PREF|" + std::to_string(targets);
  for (int j = 0; j < targets; ++j) s += "|0|t" + std::to_string(j);
  return s;
}

struct Counts {
  std::uint64_t volleys = 0, tcp_delivered = 0, tcp_failed = 0, udp_sent = 0;
};

// One volley: every robot's forged PREF to every other robot (TCP), and a BID per target
// and auction round in the name of each (UDP broadcast).
void volley(const RogueOptions& o, const std::vector<std::uint32_t>& team, net::UdpSocket& udp,
            std::uint32_t broadcast, Counts* c) {
  net::TcpClientOptions once;
  once.connect_attempts = 1;
  once.connect_timeout = std::chrono::milliseconds(100);
  for (std::uint32_t as : team) {
    const std::string me = net::format_ipv4(as);
    const std::string pref = forged_pref(me, o.targets);
    for (std::uint32_t to : team) {
      if (to == as) continue;
      const net::TcpSendOutcome r =
          net::tcp_send_one_shot(as, to, static_cast<std::uint16_t>(o.tcp_port), pref, once);
      ++(r.sent ? c->tcp_delivered : c->tcp_failed);
    }
    for (int j = 0; j < o.targets; ++j) {
      const std::string bid =
          "Q|" + me + "|BID|" + std::to_string(j) + "|" + std::to_string(j) + "|1e+300";
      if (udp.send_to(bid, as, broadcast, static_cast<std::uint16_t>(o.udp_port)).empty()) {
        ++c->udp_sent;
      }
    }
  }
  ++c->volleys;
}

void run_rogue(const RogueOptions& o) {
  const net::AddressRange range = net::parse_address_range(o.team);
  if (range.size() < 2) {
    throw std::invalid_argument("--team " + o.team + ": give at least two robot addresses A-B");
  }
  const std::optional<std::uint32_t> broadcast = net::parse_ipv4(o.broadcast);
  if (!broadcast) throw std::invalid_argument("--broadcast '" + o.broadcast + "' is not IPv4");
  std::vector<std::uint32_t> team;
  for (std::uint32_t a = range.first; a <= range.last; ++a) team.push_back(a);
  // Its own socket on another port: it sends to the team's port, it listens to nothing.
  net::UdpSocket udp(static_cast<std::uint16_t>(o.udp_port == 65535 ? 1 : o.udp_port + 1));
  std::signal(SIGINT, on_stop);
  std::signal(SIGTERM, on_stop);
  Counts c;
  const auto end = std::chrono::steady_clock::now() +
                   std::chrono::milliseconds(static_cast<std::int64_t>(o.for_s * 1000));
  std::cerr << "arena rogue: claiming " << range.to_string() << " with zero-cost PREFs and "
            << "winning BIDs for " << o.targets << " targets, every " << o.period_ms << " ms\n";
  while (!g_stop && std::chrono::steady_clock::now() < end) {
    volley(o, team, udp, *broadcast, &c);
    std::this_thread::sleep_for(std::chrono::milliseconds(o.period_ms));
  }
  if (!o.report.empty()) {
    write_json_file(o.report, {{"volleys", c.volleys},
                               {"tcp_delivered", c.tcp_delivered},
                               {"tcp_failed", c.tcp_failed},
                               {"udp_sent", c.udp_sent}});
  }
}

}  // namespace

CLI::App* add_rogue_command(CLI::App& app) {
  auto o = std::make_shared<RogueOptions>();
  CLI::App* c = app.add_subcommand(
      "rogue",
      "A rogue robot inside the team's subnet (docs/security.md): speaks as every robot of "
      "--team to the others, zero-cost PREFs and winning BIDs, until --for or a signal");
  c->add_option("--team", o->team, "robot addresses A-B it claims and attacks")
      ->capture_default_str();
  c->add_option("--broadcast", o->broadcast, "UDP broadcast address")->capture_default_str();
  c->add_option("--targets", o->targets, "targets t0..t(N-1) to claim")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  c->add_option("--udp-port", o->udp_port, "the team's UDP port")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  c->add_option("--tcp-port", o->tcp_port, "the team's TCP port")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  c->add_option("--period-ms", o->period_ms, "wall milliseconds between volleys")
      ->check(CLI::Range(1, 60000))
      ->capture_default_str();
  c->add_option("--for", o->for_s, "wall seconds to keep at it")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--report", o->report, "write the counts of what it sent to this JSON file");
  c->callback([o] { run_rogue(*o); });
  return c;
}

}  // namespace garcia::cli
