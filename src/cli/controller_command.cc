// `arena controller`: the thesis's AppController as an interactive console. It runs in real
// time against real sockets (loopback by default) and drives whatever robots answer: simulated
// ones (`arena run --rtf`, `arena agent`) or real Garcias on a LAN.
#include <unistd.h>

#include <iostream>

#include "agents/host_controller.h"
#include "cli/commands.h"
#include "cli/host_console.h"
#include "net/address.h"
#include "net/auth.h"

namespace garcia::cli {

namespace {
struct ControllerOptions {
  std::string address = net::kLoopbackHost;         // own IPv4
  std::string broadcast = net::kLoopbackBroadcast;  // UDP broadcast address
  std::uint16_t udp_port = net::kDefaultUdpPort;    // UDP port
  std::uint16_t tcp_port = net::kDefaultTcpPort;    // TCP port
  std::string control_key;                          // team key file; empty = none
  std::string control_auth;                         // off, sign, require ("": by the key)
};

void run_controller(const ControllerOptions& o) {
  net::EndpointConfig e;
  e.address = o.address;
  e.broadcast_address = o.broadcast;
  e.udp_port = o.udp_port;
  e.tcp_port = o.tcp_port;
  e.auth = net::auth_config(o.control_auth, o.control_key);
  agents::HostController host(e, {}, nullptr, nullptr);  // wall clock, no lockstep
  host.start();
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) name[0] = '\0';
  ConsoleNetInfo info{name, o.address, o.broadcast, o.udp_port, o.tcp_port};
  HostConsole console(host, info, std::cin, std::cout);
  console.run();
  host.stop();
}
}  // namespace

CLI::App* add_controller_command(CLI::App& app) {
  auto opts = std::make_shared<ControllerOptions>();
  CLI::App* c = app.add_subcommand(
      "controller",
      "The host's interactive menu (the thesis's AppController): build the map, set robot and "
      "target locations, send BEGIN/STOP/QUIT, show the map. Real time, real sockets.");
  c->add_option("--address", opts->address, "this host's IPv4 address (field 1, TCP source)")
      ->capture_default_str();
  c->add_option("--broadcast", opts->broadcast, "UDP broadcast address")->capture_default_str();
  c->add_option("--udp-port", opts->udp_port, "UDP port")->capture_default_str();
  c->add_option("--tcp-port", opts->tcp_port, "TCP port")->capture_default_str();
  c->add_option("--control-key", opts->control_key,
                "Team key file: sign CONTROL, verify the robots (docs/security.md)");
  c->add_option("--control-auth", opts->control_auth,
                "off, sign or require (default: require with a key, off without)");
  c->callback([opts] { run_controller(*opts); });
  return c;
}

}  // namespace garcia::cli
