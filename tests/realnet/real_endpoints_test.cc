// Real endpoints across real interfaces (root): network namespaces on a bridge of their own,
// the test's own thesis_host in "host", standalone `arena agent` robots in "sim" and "robot",
// stray traffic from "stray". Each TEST has its own subnet 10.77.<n>.0/24 and namespaces.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <set>
#include <thread>

#include "netns_lab.h"
#include "realnet_paths.h"
#include "team_exchange.h"

namespace realnet {
namespace {

using nlohmann::json;
using std::chrono::seconds;

// Four robots: three in "sim", one in "robot", all simulated Garcias; four targets.
ExchangeSpec four_robot_spec(int udp_port, int tcp_port) {
  ExchangeSpec s;
  s.robots = {{"sim", 10, 9, 0}, {"sim", 11, 9, 2}, {"sim", 12, 9, 4}, {"robot", 20, 9, 6}};
  s.targets = {{6, 1}, {6, 3}, {7, 5}, {6, 7}};
  s.udp_port = udp_port;
  s.tcp_port = tcp_port;
  return s;
}

std::unique_ptr<NetnsLab> lab_for(const std::string& tag, int subnet) {
  auto lab = std::make_unique<NetnsLab>(tag, subnet, lab_log_dir(tag));
  lab->add_node("host", {2});
  lab->add_node("sim", {10, 11, 12});
  lab->add_node("robot", {20});
  lab->add_node("stray", {66});
  return lab;
}

std::string logs_of(NetnsLab& lab, const std::vector<LabProcess>& ps) {
  std::string out;
  for (const LabProcess& p : ps) out += "--- " + p.name + "\n" + lab.log(p);
  return out;
}

// QUIT ends every robot process with exit 0 (checked before anyone reads their results).
::testing::AssertionResult all_quit(NetnsLab& lab, std::vector<LabProcess>& robots) {
  for (LabProcess& p : robots) {
    const int rc = lab.wait(p, std::chrono::milliseconds(15000));
    if (rc != 0) {
      return ::testing::AssertionFailure() << p.name << " ended with " << rc << " (-1: still "
                                           << "running) after QUIT, not 0\n"
                                           << lab.log(p);
    }
  }
  return ::testing::AssertionSuccess();
}

// The checks of a completed exchange: one assignment, valid, everyone at its target, and the
// host saw each robot's new LOC (the assigned target) in its beacons.
void expect_exchange_succeeded(const NetnsLab& lab, const ExchangeSpec& spec, const json& host,
                               const std::string& log_dir) {
  EXPECT_EQ(host["outcome"], "arrived") << host.dump(2);
  std::vector<json> results;
  for (std::size_t i = 0; i < spec.robots.size(); ++i) {
    results.push_back(read_json(log_dir + "/agent" + std::to_string(i) + ".json"));
  }
  const json& first = results.front()["decisions"].at(0);
  const auto robots = first["robots"].get<std::vector<std::string>>();
  const auto assignment = first["assignment"].get<std::vector<int>>();
  ASSERT_EQ(robots.size(), spec.robots.size()) << first.dump(2);
  // Valid: every robot a distinct target in range (4 robots, 4 targets: all assigned).
  std::set<int> used;
  for (int t : assignment) {
    EXPECT_GE(t, 0);
    EXPECT_LT(t, static_cast<int>(spec.targets.size()));
    used.insert(t);
  }
  EXPECT_EQ(used.size(), assignment.size()) << "two robots share a target";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const json& r = results[i];
    SCOPED_TRACE(r["address"].get<std::string>());
    EXPECT_EQ(r["ended"], "quit");
    ASSERT_EQ(r["decisions"].size(), 1u);
    const json& d = r["decisions"][0];
    EXPECT_EQ(d["robots"].get<std::vector<std::string>>(), robots) << "matrix rows differ";
    EXPECT_EQ(d["assignment"].get<std::vector<int>>(), assignment) << "assignments differ";
    EXPECT_EQ(d["outcome"], "arrived") << d.dump(2);
    const int row = d["self_row"].get<int>();
    ASSERT_GE(row, 0);
    EXPECT_EQ(robots[static_cast<std::size_t>(row)], r["address"]);
    const int t = assignment[static_cast<std::size_t>(row)];
    const json target = json::array({spec.targets[static_cast<std::size_t>(t)].first,
                                     spec.targets[static_cast<std::size_t>(t)].second});
    EXPECT_EQ(d["own_target"], t);
    EXPECT_EQ(r["final_cell"], target) << "LOC after the motion";
    if (r["body"] == "sim") {
      EXPECT_EQ(r["true_cell"], target) << "where the simulated body is";
    }
    // The host's view: the robot's beacons carried the new LOC.
    bool seen = false;
    for (const json& h : host["robots"]) {
      if (h["ip"] == r["address"]) {
        seen = true;
        EXPECT_EQ(h["last_loc"], target) << h.dump(2);
        EXPECT_TRUE(h["moved"].get<bool>());
      }
    }
    EXPECT_TRUE(seen) << "the host never heard of this robot";
  }
  (void)lab;
}

void run_exchange(const std::string& tag, int subnet, int udp_port, int tcp_port) {
  std::unique_ptr<NetnsLab> lab;
  try {
    lab = lab_for(tag, subnet);
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  const ExchangeSpec spec = four_robot_spec(udp_port, tcp_port);
  const std::string dir = lab->log_dir();
  std::vector<LabProcess> robots = start_robots(*lab, spec, dir);
  const std::string ready = wait_robots_ready(*lab, spec, robots, dir, seconds(60));
  ASSERT_EQ(ready, "") << logs_of(*lab, robots);
  LabProcess host = spawn_host(*lab, spec, dir + "/host.json", true);
  const int rc = lab->wait(host, seconds(150));
  ASSERT_EQ(rc, 0) << lab->log(host) << logs_of(*lab, robots);
  ASSERT_TRUE(all_quit(*lab, robots));
  expect_exchange_succeeded(*lab, spec, read_json(dir + "/host.json"), dir);
}

TEST(RealEndpointsTest, StandaloneRobotsAndTheTestHostAgreeAcrossNamespaces) {
  run_exchange("exchange", 10, 9025, 9100);
}

TEST(RealEndpointsTest, SameExchangeOnTheThesisDefaultPorts) {
  run_exchange("thesis-ports", 11, 8025, 8100);
}

TEST(RealEndpointsTest, StrayHostOutsideAllowHostsCannotStopTheTeam) {
  std::unique_ptr<NetnsLab> lab;
  try {
    lab = lab_for("stray", 12);
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  ExchangeSpec spec = four_robot_spec(8025, 8100);
  spec.allow_hosts = lab->address(2) + "/32";
  const std::string dir = lab->log_dir();
  std::vector<LabProcess> robots = start_robots(*lab, spec, dir);
  std::vector<std::string> quit = {stray_host_bin(), "quit",        "--ip",
                                   lab->address(66), "--broadcast", lab->broadcast()};
  for (const RobotSpec& r : spec.robots) {
    quit.push_back("--robot");
    quit.push_back(lab->address(r.host));
  }
  // Only robots whose sockets are bound can refuse anything: wait for their ready files.
  const std::string ready = wait_robots_ready(*lab, spec, robots, dir, seconds(60));
  ASSERT_EQ(ready, "") << logs_of(*lab, robots);
  const int tcp_messages = static_cast<int>(2 * robots.size());  // STOP and QUIT to each robot
  LabProcess plain = lab->spawn("stray", "stray_quit", quit);
  ASSERT_EQ(lab->wait(plain, seconds(20)), 0) << lab->log(plain);
  // Every robot took both TCP messages (STOP, QUIT): the refusals below are real ones.
  EXPECT_EQ(output_json(*lab, plain)["tcp_delivered"], tcp_messages) << lab->log(plain);
  quit.push_back("--spoof");  // field 1 claims to be the allowed host
  quit.push_back(lab->address(2));
  LabProcess spoofed = lab->spawn("stray", "stray_quit_spoofed", quit);
  ASSERT_EQ(lab->wait(spoofed, seconds(20)), 0) << lab->log(spoofed);
  EXPECT_EQ(output_json(*lab, spoofed)["tcp_delivered"], tcp_messages) << lab->log(spoofed);
  std::this_thread::sleep_for(seconds(1));
  for (LabProcess& p : robots) {
    EXPECT_TRUE(lab->running(p)) << p.name << " stopped after a stray QUIT\n" << lab->log(p);
  }
  // The allowed host still runs the whole exchange, and its QUIT ends everyone.
  LabProcess host = spawn_host(*lab, spec, dir + "/host.json", true);
  ASSERT_EQ(lab->wait(host, seconds(150)), 0) << lab->log(host) << logs_of(*lab, robots);
  ASSERT_TRUE(all_quit(*lab, robots));
  expect_exchange_succeeded(*lab, spec, read_json(dir + "/host.json"), dir);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const json r = read_json(dir + "/agent" + std::to_string(i) + ".json");
    // STOP and QUIT, by broadcast and by TCP, plain and spoofed: exactly 8 refusals per robot
    // (the allowed host's CONTROL is never refused).
    EXPECT_EQ(r["endpoint"]["refused"].get<int>(), 8) << r["endpoint"].dump();
  }
}

TEST(RealEndpointsTest, ThousandStrayDatagramsAndTcpMessagesLeaveTheRobotAnsweringWhere) {
  std::unique_ptr<NetnsLab> lab;
  try {
    lab = lab_for("fuzz", 13);
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
  ExchangeSpec spec;
  spec.robots = {{"robot", 20, 9, 6}};
  spec.targets = {{7, 5}};
  spec.allow_hosts = lab->address(2) + "/32";
  const std::string dir = lab->log_dir();
  std::vector<LabProcess> robots = start_robots(*lab, spec, dir);
  const std::string ready = wait_robots_ready(*lab, spec, robots, dir, seconds(60));
  ASSERT_EQ(ready, "") << logs_of(*lab, robots);
  // The host places the robot and sends it to its target; no QUIT yet.
  LabProcess host = spawn_host(*lab, spec, dir + "/host.json", false);
  ASSERT_EQ(lab->wait(host, seconds(120)), 0) << lab->log(host) << logs_of(*lab, robots);
  LabProcess fuzz =
      lab->spawn("stray", "stray_fuzz",
                 {stray_host_bin(), "fuzz", "--ip", lab->address(66), "--robot", lab->address(20),
                  "--broadcast", lab->broadcast(), "--seed", "20080501", "--datagrams", "1000",
                  "--tcp", "1000", "--expect", "7,5", "--timeout", "20"});
  ASSERT_EQ(lab->wait(fuzz, seconds(180)), 0) << lab->log(fuzz) << logs_of(*lab, robots);
  const json sent = output_json(*lab, fuzz);
  EXPECT_EQ(sent["udp_sent"], 1000) << sent.dump(2);
  EXPECT_EQ(sent["udp_failed"], 0) << sent.dump(2);
  EXPECT_EQ(sent["tcp_sent"], 1000) << sent.dump(2);
  EXPECT_EQ(sent["tcp_failed"], 0) << sent.dump(2);
  ASSERT_TRUE(lab->running(robots[0])) << lab->log(robots[0]);
  // Only the allowed host's QUIT ends it.
  LabProcess quit = lab->spawn("host", "host_quit",
                               {stray_host_bin(), "quit", "--ip", lab->address(2), "--broadcast",
                                lab->broadcast(), "--robot", lab->address(20)});
  ASSERT_EQ(lab->wait(quit, seconds(20)), 0) << lab->log(quit);
  ASSERT_TRUE(all_quit(*lab, robots));
  const json r = read_json(dir + "/agent0.json");
  EXPECT_EQ(r["ended"], "quit");
  EXPECT_EQ(r["final_cell"], json::array({7, 5}));
  EXPECT_GT(r["endpoint"]["rejected"].get<int>() + r["endpoint"]["ignored"].get<int>(), 500)
      << r["endpoint"].dump();
}

}  // namespace
}  // namespace realnet
