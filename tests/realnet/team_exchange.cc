#include "team_exchange.h"

#include <fstream>
#include <stdexcept>
#include <thread>

#include "realnet_paths.h"

namespace realnet {

std::vector<LabProcess> start_robots(NetnsLab& lab, const ExchangeSpec& spec,
                                     const std::string& log_dir) {
  std::vector<LabProcess> out;
  int i = 0;
  for (const RobotSpec& r : spec.robots) {
    const std::string name = "agent" + std::to_string(i);
    const std::size_t team = spec.expected_robots > 0
                                 ? static_cast<std::size_t>(spec.expected_robots)
                                 : spec.robots.size();
    std::vector<std::string> argv = {arena_bin(),
                                     "agent",
                                     "--address",
                                     lab.address(r.host),
                                     "--broadcast",
                                     lab.broadcast(),
                                     "--udp-port",
                                     std::to_string(spec.udp_port),
                                     "--tcp-port",
                                     std::to_string(spec.tcp_port),
                                     "--name",
                                     "r" + std::to_string(i),
                                     "--body",
                                     r.body,
                                     "--start",
                                     std::to_string(r.row),
                                     std::to_string(r.col),
                                     "--beacon-min",
                                     "0.3",
                                     "--beacon-max",
                                     "0.8",
                                     "--expected-robots",
                                     std::to_string(team),
                                     "--seed",
                                     "7",
                                     "--time-limit",
                                     "240",
                                     "--result",
                                     log_dir + "/" + name + ".json"};
    if (!spec.allow_hosts.empty()) {
      argv.push_back("--allow-hosts");
      argv.push_back(spec.allow_hosts);
    }
    out.push_back(lab.spawn(r.role, name, argv));
    ++i;
  }
  return out;
}

std::vector<std::string> host_argv(const NetnsLab& lab, const ExchangeSpec& spec,
                                   const std::string& report_path, bool quit) {
  std::vector<std::string> argv = {thesis_host_bin(),
                                   "--ip",
                                   lab.address(spec.host),
                                   "--broadcast",
                                   lab.broadcast(),
                                   "--udp-port",
                                   std::to_string(spec.udp_port),
                                   "--tcp-port",
                                   std::to_string(spec.tcp_port),
                                   "--rows",
                                   "10",
                                   "--cols",
                                   "8",
                                   "--discover-timeout",
                                   "30",
                                   "--timeout",
                                   std::to_string(spec.host_timeout_s),
                                   "--settle",
                                   "1.0",
                                   "--report",
                                   report_path};
  for (const RobotSpec& r : spec.robots) {
    argv.push_back("--robot");
    argv.push_back(lab.address(r.host) + "=" + std::to_string(r.row) + "," + std::to_string(r.col) +
                   ",N");
  }
  for (const auto& [row, col] : spec.targets) {
    argv.push_back("--target");
    argv.push_back(std::to_string(row) + "," + std::to_string(col));
  }
  if (!quit) argv.push_back("--no-quit");
  return argv;
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  return nlohmann::json::parse(in);
}

bool wait_robots_listening(NetnsLab& lab, std::vector<LabProcess>& robots,
                           std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  for (LabProcess& p : robots) {
    // arena agent logs this line once its UDP socket and TCP server are bound.
    while (lab.log(p).find("standalone robot") == std::string::npos) {
      if (!lab.running(p) || std::chrono::steady_clock::now() >= until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  return true;
}

}  // namespace realnet
