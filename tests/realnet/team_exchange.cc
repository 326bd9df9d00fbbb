#include "team_exchange.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <thread>

#include "raw_wire.h"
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
                                     log_dir + "/" + name + ".json",
                                     "--ready-file",
                                     log_dir + "/" + name + ".ready"};
    if (!spec.allow_hosts.empty()) {
      argv.push_back("--allow-hosts");
      argv.push_back(spec.allow_hosts);
    }
    std::filesystem::remove(log_dir + "/" + name + ".json");
    std::filesystem::remove(log_dir + "/" + name + ".ready");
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

LabProcess spawn_host(NetnsLab& lab, const ExchangeSpec& spec, const std::string& report_path,
                      bool quit) {
  std::filesystem::remove(report_path);
  return lab.spawn("host", "thesis_host", host_argv(lab, spec, report_path, quit));
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  return nlohmann::json::parse(in);
}

nlohmann::json output_json(const NetnsLab& lab, const LabProcess& p) {
  return nlohmann::json::parse(lab.log(p));  // throws on anything but one JSON document
}

std::string wait_robots_ready(NetnsLab& lab, const ExchangeSpec& spec,
                              std::vector<LabProcess>& robots, const std::string& log_dir,
                              std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    LabProcess& p = robots[i];
    const std::string path = log_dir + "/" + p.name + ".ready";
    // arena agent renames the file into place whole, after binding its sockets.
    while (!std::filesystem::exists(path)) {
      if (!lab.running(p)) return p.name + " ended before it was ready";
      if (std::chrono::steady_clock::now() >= until) return p.name + " not ready in time";
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::ifstream in(path);
    std::string address;
    std::getline(in, address);
    const std::string expected = lab.address(spec.robots.at(i).host);
    if (address != expected) {
      return p.name + " ready file says '" + address + "', expected " + expected;
    }
  }
  return "";
}

std::string wait_beacons(const NetnsLab& lab, const std::string& role, int port,
                         const std::vector<std::string>& addresses,
                         std::chrono::milliseconds timeout) {
  std::set<std::string> missing(addresses.begin(), addresses.end());
  lab.within(role, [&] {
    const Fd sock = udp_socket("0.0.0.0", static_cast<std::uint16_t>(port));
    const auto until = Clock::now() + timeout;
    while (!missing.empty() && Clock::now() < until) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
      const auto d = udp_receive(sock, left);
      if (!d) break;
      const auto f = split_fields(c_string(d->bytes));
      if (f.size() >= 2 && f[0] == "BEACON" && f[1] == d->from_ip) missing.erase(f[1]);
    }
  });
  std::string out;
  for (const std::string& a : missing) out += (out.empty() ? "no beacon from " : ", ") + a;
  return out;
}

}  // namespace realnet
