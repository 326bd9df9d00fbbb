// `arena run --host external` across real interfaces (root): the test's own thesis_host in
// "host", 3 simulated robots of one `arena run` bound with --bind to addresses of "sim" and
// broadcasting on the subnet's broadcast address, one standalone `arena agent --body sim` in
// "robot". Its own subnet 10.77.20.0/24 and namespaces (tag "ext-host").
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>

#include "netns_lab.h"
#include "realnet_paths.h"
#include "team_exchange.h"

namespace realnet {
namespace {

using nlohmann::json;
using std::chrono::seconds;

constexpr int kSubnet = 20;  // 10.77.20.0/24, distinct from the other realnet tests

// The team: robots 0-2 are the simulated robots of `arena run` in "sim" (addresses .10-.12 in
// the order --bind gives them), robot 3 is the standalone agent in "robot".
ExchangeSpec team_spec() {
  ExchangeSpec s;
  s.robots = {{"sim", 10, 9, 0}, {"sim", 11, 9, 2}, {"sim", 12, 9, 4}, {"robot", 20, 9, 6}};
  s.targets = {{6, 1}, {6, 3}, {7, 5}, {6, 7}};
  s.udp_port = 9325;
  s.tcp_port = 9400;
  s.allow_hosts = "10.77.20.2/32";
  s.expected_robots = 4;
  s.host_timeout_s = 150;
  return s;
}

// A scenario for `arena run` whose start cells are the host's LOC for robots 0-2 (so the
// placement never lands one robot on another) and whose own target is not the host's.
std::string write_scenario(const std::string& dir, const ExchangeSpec& spec) {
  json robots = json::array();
  for (int i = 0; i < 3; ++i) {
    const RobotSpec& r = spec.robots[static_cast<std::size_t>(i)];
    robots.push_back({{"row", r.row}, {"col", r.col}});
  }
  const json scenario = {{"name", "external-host-netns"},
                         {"robots", robots},
                         {"targets", json::array({{{"row", 0}, {"col", 0}}})},
                         {"time_limit_s", 400}};
  const std::string path = dir + "/scenario.json";
  std::ofstream(path) << scenario.dump(2);
  return path;
}

TEST(ExternalHostTest, SimulatedTeamOfArenaRunJoinsAStandaloneRobotUnderAnOutsideHost) {
  std::unique_ptr<NetnsLab> lab;
  try {
    lab = std::make_unique<NetnsLab>("ext-host", kSubnet, lab_log_dir("ext-host"));
    lab->add_node("host", {2});
    lab->add_node("sim", {10, 11, 12});
    lab->add_node("robot", {20});
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  const ExchangeSpec spec = team_spec();
  const std::string dir = lab->log_dir();
  const std::string out = dir + "/run";
  std::filesystem::remove_all(out);
  std::vector<std::string> run_argv = {arena_bin(),
                                       "run",
                                       write_scenario(dir, spec),
                                       "--quiet",
                                       "--no-image",
                                       "--host",
                                       "external",
                                       "--expected-robots",
                                       "4",
                                       "--bind",
                                       lab->address(10) + "-" + lab->address(12),
                                       "--broadcast",
                                       lab->broadcast(),
                                       "--allow-hosts",
                                       spec.allow_hosts,
                                       "--udp-port",
                                       std::to_string(spec.udp_port),
                                       "--tcp-port",
                                       std::to_string(spec.tcp_port),
                                       "--out",
                                       out};
  LabProcess sim = lab->spawn("sim", "arena_run", run_argv);
  ExchangeSpec agent_only = spec;
  agent_only.robots = {spec.robots[3]};
  std::vector<LabProcess> agents = start_robots(*lab, agent_only, dir);
  const std::string ready = wait_robots_ready(*lab, agent_only, agents, dir, seconds(60));
  ASSERT_EQ(ready, "") << lab->log(agents[0]);
  // arena run has no ready file: its robots are up once the host's namespace hears their
  // beacons (sent only after their sockets are bound).
  const std::string heard =
      wait_beacons(*lab, "host", spec.udp_port,
                   {lab->address(10), lab->address(11), lab->address(12)}, seconds(90));
  ASSERT_EQ(heard, "") << lab->log(sim);

  LabProcess host = spawn_host(*lab, spec, dir + "/host.json", true);
  ASSERT_EQ(lab->wait(host, seconds(240)), 0) << lab->log(host) << "--- arena run\n"
                                              << lab->log(sim) << "--- agent\n"
                                              << lab->log(agents[0]);
  // QUIT ended every process: arena run completed (exit 0), the agent quit (exit 0).
  ASSERT_EQ(lab->wait(sim, std::chrono::milliseconds(20000)), 0) << lab->log(sim);
  ASSERT_EQ(lab->wait(agents[0], std::chrono::milliseconds(15000)), 0) << lab->log(agents[0]);

  const json result = read_json(out + "/result.json");
  const json agent = read_json(dir + "/agent0.json");
  const json host_report = read_json(dir + "/host.json");
  EXPECT_EQ(result["outcome"], "completed") << result["reason"];
  EXPECT_NE(result["reason"].get<std::string>().find("QUIT from the external host"),
            std::string::npos);
  EXPECT_TRUE(result["agreement"].get<bool>());
  EXPECT_TRUE(result["valid"].get<bool>());
  EXPECT_EQ(agent["ended"], "quit");
  ASSERT_EQ(agent["decisions"].size(), 1u) << agent.dump(2);

  // The agent's view of the whole team: 4 rows, every robot a distinct target.
  const json& d = agent["decisions"][0];
  const auto rows = d["robots"].get<std::vector<std::string>>();
  const auto assignment = d["assignment"].get<std::vector<int>>();
  ASSERT_EQ(rows.size(), 4u) << d.dump(2);
  std::set<int> used(assignment.begin(), assignment.end());
  EXPECT_EQ(used.size(), 4u) << "two robots share a target";
  for (int t : assignment) {
    EXPECT_GE(t, 0);
    EXPECT_LT(t, 4);
  }
  auto target_of = [&](const std::string& address) {
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (rows[k] == address) return assignment[k];
    }
    ADD_FAILURE() << address << " is not in the agent's matrix";
    return -1;
  };
  auto cell_json = [&](int t) {
    const auto& c = spec.targets.at(static_cast<std::size_t>(t));
    return json::array({c.first, c.second});
  };
  auto host_robot = [&](const std::string& address) {
    for (const json& h : host_report["robots"]) {
      if (h["ip"] == address) return h;
    }
    ADD_FAILURE() << "the host never heard of " << address;
    return json::object();
  };

  // The simulated robots: each one's view equals the agent's, and each drove to its target.
  ASSERT_EQ(result["robots"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const json& r = result["robots"][static_cast<std::size_t>(i)];
    const std::string address = r["address"].get<std::string>();
    SCOPED_TRACE(address);
    EXPECT_EQ(address, lab->address(10 + i)) << "--bind gives robot i the i-th address";
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(r["view"][static_cast<std::size_t>(k)], target_of(lab->address(10 + k)));
    }
    const int t = target_of(address);
    EXPECT_EQ(r["target"], t);
    ASSERT_TRUE(r["distance_to_target_m"].is_number()) << r.dump(2);
    EXPECT_LT(r["distance_to_target_m"].get<double>(), 0.05) << r.dump(2);
    const json h = host_robot(address);
    EXPECT_EQ(h["last_loc"], cell_json(t)) << "the new LOC in its beacons: " << h.dump(2);
    EXPECT_TRUE(h["moved"].get<bool>());
  }
  // The standalone robot agrees with itself, sits at its target, and told the host so.
  const int own = target_of(lab->address(20));
  EXPECT_EQ(d["own_target"], own);
  EXPECT_EQ(agent["true_cell"], cell_json(own));
  const json h = host_robot(lab->address(20));
  EXPECT_EQ(h["last_loc"], cell_json(own)) << h.dump(2);
  EXPECT_EQ(host_report["outcome"], "arrived") << host_report.dump(2);
}

}  // namespace
}  // namespace realnet
