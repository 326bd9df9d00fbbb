#include "episode/network_check.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "episode/scenario_json.h"
#include "net/address.h"
#include "net/address_range.h"
#include "net/message.h"

namespace garcia::episode {

namespace {

// The addresses the endpoints bind: every robot's, then the built-in host's.
std::vector<std::string> bound_addresses(const Scenario& s, bool external) {
  const NetworkSpec& n = s.network;
  const std::size_t count = s.robots.size();
  std::vector<std::string> bound;
  if (!n.bind.empty()) {
    bound = net::parse_address_range(n.bind).take(count);
    if ((*net::parse_ipv4(bound.front()) >> 8) != (*net::parse_ipv4(bound.back()) >> 8)) {
      throw std::invalid_argument("--bind '" + n.bind + "': the " + std::to_string(count) +
                                  " robot addresses " + bound.front() + ".." + bound.back() +
                                  " cross a /24 boundary; pick a range inside one /24");
    }
    if (bound.front() != n.robot_base) {
      throw std::invalid_argument("network.robot_base " + n.robot_base +
                                  " is not the first address of network.bind " + n.bind +
                                  "; leave robot_base out with bind");
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      bound.push_back(robot_address(n, static_cast<int>(i)));
    }
  }
  if (!external) bound.push_back(n.host_address);
  return bound;
}

}  // namespace

void check_network(const Scenario& s) {
  const NetworkSpec& n = s.network;
  const bool external = n.host == HostKind::kExternal;
  // A TAR (and every robot's PREF) too long for the 512-byte buffer travels as TARC / PREFC
  // parts (net/chunking.h), which only this project's endpoints read; the parts name targets
  // t0..t9999, so that is the one limit left.
  if (s.targets.size() > static_cast<std::size_t>(net::kMaxChunkedEntries)) {
    throw std::invalid_argument(
        "targets: " + std::to_string(s.targets.size()) + " targets, over the " +
        std::to_string(net::kMaxChunkedEntries) +
        " the protocol can name (keys t0..t9999, even in TARC/PREFC parts); use at most " +
        std::to_string(net::kMaxChunkedEntries));
  }
  if (external && s.clock.mode == ClockMode::kLockstep) {
    throw std::invalid_argument(
        "clock.mode: an external host needs the realtime clock (lockstep cannot wait for a "
        "process outside the run); use --clock realtime or leave --clock out");
  }
  if (!external && n.expected_robots != 0) {
    throw std::invalid_argument(
        "--expected-robots is for --host external (the built-in host "
        "knows the team); leave it out or add --host external");
  }
  const std::vector<std::string> bound = bound_addresses(s, external);
  try {
    net::check_broadcast(n.broadcast, bound);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--broadcast: ") + e.what() +
                                (external ? "" : " (the built-in host binds --host-address)"));
  }
  const HostOptions h = host_options(n);
  if (!external && !h.allow_control.allows(n.host_address)) {
    throw std::invalid_argument("--allow-hosts " + h.allow_control.to_string() +
                                " leaves out the built-in host (" + n.host_address +
                                "), so nothing could command the robots; add it or use "
                                "--host external");
  }
}

HostOptions host_options(const NetworkSpec& n) {
  HostOptions h;
  h.external = n.host == HostKind::kExternal;
  h.expected_robots = n.expected_robots;
  if (!n.allow_hosts.empty()) h.allow_control = net::AllowList::parse(n.allow_hosts);
  h.auth = net::auth_config(n.control_auth, n.control_key_file);
  return h;
}

}  // namespace garcia::episode
