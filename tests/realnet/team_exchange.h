// One protocol exchange across a namespace lab: standalone `arena agent` robots, the test's own
// thesis_host, and the checks of the issue (same valid assignment everywhere, bodies at their
// targets, new LOC seen in beacons, QUIT ends every process).
#pragma once

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "netns_lab.h"

namespace realnet {

struct RobotSpec {
  std::string role;          // lab node it runs in ("sim", "robot")
  int host = 0;              // its address 10.77.<subnet>.<host>
  int row = 0, col = 0;      // the LOC the host sends
  std::string body = "sim";  // arena agent --body
};

struct ExchangeSpec {
  std::vector<RobotSpec> robots;             // the team
  std::vector<std::pair<int, int>> targets;  // target cells
  int udp_port = 8025, tcp_port = 8100;      // ports of everyone
  int host = 2;                              // host address 10.77.<subnet>.<host>
  std::string allow_hosts;                   // --allow-hosts of the robots ("" = all)
  double host_timeout_s = 90;                // thesis_host --timeout
  int expected_robots = 0;                   // --expected-robots (0: robots.size())
};

// Launch the robots of `spec` (arena agent): robot i is process "agent<i>", its result goes to
// <log_dir>/agent<i>.json and its --ready-file to <log_dir>/agent<i>.ready (both deleted first).
std::vector<LabProcess> start_robots(NetnsLab& lab, const ExchangeSpec& spec,
                                     const std::string& log_dir);
// thesis_host argv for `spec` (report to `report_path`).
std::vector<std::string> host_argv(const NetnsLab& lab, const ExchangeSpec& spec,
                                   const std::string& report_path, bool quit);
// Start thesis_host for `spec` in "host" (process "thesis_host"), its report deleted first.
LabProcess spawn_host(NetnsLab& lab, const ExchangeSpec& spec, const std::string& report_path,
                      bool quit);
nlohmann::json read_json(const std::string& path);  // parse a JSON file; throws if unreadable
// The JSON summary a test program (stray_host) printed as its whole output; throws otherwise.
nlohmann::json output_json(const NetnsLab& lab, const LabProcess& p);
// Wait until every robot of start_robots() wrote its ready file with its own address (its UDP
// and TCP sockets are bound, its thread runs). "" when all are ready, else what went wrong.
std::string wait_robots_ready(NetnsLab& lab, const ExchangeSpec& spec,
                              std::vector<LabProcess>& robots, const std::string& log_dir,
                              std::chrono::milliseconds timeout);
// Listen in `role`'s namespace on UDP `port` until a BEACON from each of `addresses` arrived
// (field 1 and packet source both that address). "" when all were heard, else who was not.
std::string wait_beacons(const NetnsLab& lab, const std::string& role, int port,
                         const std::vector<std::string>& addresses,
                         std::chrono::milliseconds timeout);

}  // namespace realnet
