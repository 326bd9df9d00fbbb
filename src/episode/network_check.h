// How an episode is networked, checked as a whole: the scenario's network block (host, bind,
// broadcast, host_address, allow_hosts, expected_robots) must let the endpoints reach each
// other, else the run would only time out. Used by run_episode and apply_overrides; the
// messages name the `arena run` option of each field (network.bind is --bind, ...).
#pragma once

#include "episode/scenario.h"
#include "net/allow_list.h"
#include "net/auth.h"

namespace garcia::episode {

// Who drives the robots and who may command them, as the rig takes it.
struct HostOptions {
  bool external = false;         // no built-in host: a program outside the process (any that
                                 // speaks docs/protocol.md) sends MAP/LOC/TAR/BEGIN/STOP/QUIT
  int expected_robots = 0;       // external: team size each robot waits for (0: whoever is known)
  net::AllowList allow_control;  // CONTROL only from these senders (default: everyone)
  net::AuthConfig auth;          // control auth of every endpoint (key file loaded)
};

// Throws std::invalid_argument when the network block is inconsistent: an external host with
// the lockstep clock, expected_robots with the built-in host, a bind range too short or across
// a /24 or disagreeing with robot_base, a broadcast address that misses a bound address, a bad
// allow_hosts list or one that leaves out the built-in host, a bad control_auth mode, a
// control key file that cannot be read or parsed, or sign / require without one.
void check_network(const Scenario& s);

// The scenario's host fields as the rig takes them (allow_hosts parsed, the control key file
// read; call check_network first for the messages).
HostOptions host_options(const NetworkSpec& n);

}  // namespace garcia::episode
