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

// Launch the robots of `spec` (arena agent, results under the lab's log dir).
std::vector<LabProcess> start_robots(NetnsLab& lab, const ExchangeSpec& spec,
                                     const std::string& log_dir);
// thesis_host argv for `spec` (report to `report_path`).
std::vector<std::string> host_argv(const NetnsLab& lab, const ExchangeSpec& spec,
                                   const std::string& report_path, bool quit);
nlohmann::json read_json(const std::string& path);  // parse a JSON file; throws if unreadable
// Wait until every robot logged that its endpoint is bound (sockets open); false on timeout.
bool wait_robots_listening(NetnsLab& lab, std::vector<LabProcess>& robots,
                           std::chrono::milliseconds timeout);

}  // namespace realnet
