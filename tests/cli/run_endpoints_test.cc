// Tests of the real-endpoint options of `arena run` (src/cli/run_command.cc, the external-host
// branch of src/episode/episode.cc): --host, --bind, --broadcast, --allow-hosts refuse bad input
// with a message saying what to do, and an external host program (the realnet tests'
// thesis_host, speaking only docs/protocol.md) drives a loopback run to QUIT. Ports 23500-23599.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "../episode/test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;
using testing::TempDir;

using testing::arena_binary;

// `arena run ARGS` in `tmp` (quiet, no image, ports 23500/23501); returns the exit status.
int run_with(const TempDir& tmp, const std::string& args, std::string* out) {
  return testing::run_command("cd '" + tmp.str() + "' && '" + arena_binary() +
                                  "' --log-level warn run --quiet --no-image --time-limit 5 "
                                  "--udp-port 23500 --tcp-port 23501 " +
                                  args,
                              out);
}

// The run refuses `args` with exit status `code` (1: bad option value; CLI11's own checks exit
// with its code) and an error containing `message`, and writes no result.
void expect_refused(const TempDir& tmp, const std::string& args, const std::string& message,
                    int code = 1) {
  std::string out;
  EXPECT_EQ(run_with(tmp, args, &out), code) << args << "\n" << out;
  EXPECT_NE(out.find(message), std::string::npos) << args << "\n" << out;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out/result.json"))) << args;
}

TEST(RunEndpoints, BadBindIsRefused) {
  TempDir tmp("cli-ep-bind");
  expect_refused(tmp, "--bind 10.77.0.300-10.77.0.310 --broadcast 10.77.0.255",
                 "--bind address '10.77.0.300' is not a dotted IPv4 address");
  expect_refused(tmp, "--bind 10.77.0.19-10.77.0.10 --broadcast 10.77.0.255",
                 "the range ends before it starts; write LOW-HIGH");
  expect_refused(tmp, "--bind 224.0.0.10-224.0.0.19 --broadcast 224.0.0.255",
                 "cannot be an interface's own address");
  expect_refused(
      tmp, "--host external --robots 4 --bind 10.77.0.253-10.77.1.20 --broadcast 10.77.255.255",
      "cross a /24 boundary; pick a range inside one /24");
}

TEST(RunEndpoints, TooShortRangeIsRefused) {
  TempDir tmp("cli-ep-short");
  expect_refused(tmp, "--robots 3 --bind 10.77.0.10-10.77.0.11 --broadcast 10.77.0.255",
                 "--bind 10.77.0.10-10.77.0.11 gives 2 address(es) but 3 robots need one each: "
                 "widen the range");
}

TEST(RunEndpoints, UnreachableBroadcastIsRefused) {
  TempDir tmp("cli-ep-bcast");
  expect_refused(tmp, "--host external --bind 10.77.0.10-10.77.0.19 --broadcast 10.78.0.255",
                 "--broadcast: --broadcast 10.78.0.255 does not reach 10.77.0.10");
  // --bind without --broadcast keeps the loopback broadcast, which cannot reach 10.77.0.x.
  expect_refused(tmp, "--host external --bind 10.77.0.10-10.77.0.19",
                 "--broadcast 127.255.255.255 does not reach 10.77.0.10");
  // The built-in host stays on 127.0.0.2 unless --host-address moves it.
  expect_refused(tmp, "--bind 10.77.0.10-10.77.0.19 --broadcast 10.77.0.255",
                 "does not reach 127.0.0.2");
  expect_refused(tmp, "--broadcast 10.255.255.255", "does not reach 127.0.0.10");
}

TEST(RunEndpoints, ExternalHostRejectsLockstep) {
  TempDir tmp("cli-ep-lockstep");
  expect_refused(tmp, "--host external --clock lockstep",
                 "--host external needs --clock realtime: the lockstep clock cannot wait for a "
                 "host outside this process");
  expect_refused(tmp, "--host outside", "--host: outside not in {built-in,external}", 1);
  expect_refused(tmp, "--expected-robots 4", "--expected-robots is for --host external");
}

TEST(RunEndpoints, BadAllowHostsIsRefused) {
  TempDir tmp("cli-ep-allow");
  expect_refused(tmp, "--allow-hosts 10.77.0.1/24", "did you mean 10.77.0.0/24?");
  expect_refused(tmp, "--allow-hosts 10.77.0.0/33", "10.77.0.0/33");
  expect_refused(tmp, "--allow-hosts 10.77.0.0/24",
                 "--allow-hosts 10.77.0.0/24 leaves out the built-in host (127.0.0.2)");
}

// An external host on loopback: 3 simulated robots beacon, thesis_host (a separate process
// written against docs/protocol.md only) sends MAP, LOC, TAR, BEGIN, watches the beacons and QUITs.
TEST(RunEndpoints, ExternalHostDrivesALoopbackRunToQuit) {
  TempDir tmp("cli-ep-external");
  const std::string host_bin = CLI_THESIS_HOST;
  ASSERT_TRUE(std::filesystem::exists(host_bin)) << host_bin;
  // Start cells = the LOC the host sends, so placing a robot never lands it on another one;
  // the scenario's own targets are not the host's (TAR replaces them).
  const std::string scenario = tmp.file("scenario.json");
  std::ofstream(scenario) << R"({"robots": [{"row": 9, "col": 1}, {"row": 9, "col": 4},
                                            {"row": 9, "col": 7}],
                                 "targets": [{"row": 0, "col": 0}]})";
  std::string run_out;
  std::thread run([&] {
    const int rc = testing::run_command(
        "cd '" + tmp.str() + "' && '" + arena_binary() + "' --log-level warn run '" + scenario +
            "' --quiet --host external --seed 5 --rtf 3 "
            "--time-limit 400 --udp-port 23510 --tcp-port 23511 --expected-robots 3 "
            "--bind 127.0.0.60-127.0.0.62 --allow-hosts 127.0.0.3/32",
        &run_out);
    run_out = "exit " + std::to_string(rc) + "\n" + run_out;
  });
  const std::string report = tmp.file("host.json");
  std::string host_out;
  const int host_rc = testing::run_command(
      "'" + host_bin +
          "' --ip 127.0.0.3 --broadcast 127.255.255.255 --udp-port 23510 --tcp-port 23511 "
          "--rows 10 --cols 8 --robot 127.0.0.60=9,1,N --robot 127.0.0.61=9,4,N "
          "--robot 127.0.0.62=9,7,N --target 3,1 --target 3,4 --target 3,7 "
          "--discover-timeout 30 --timeout 120 --settle 1.0 --report '" +
          report + "'",
      &host_out);
  run.join();
  EXPECT_EQ(host_rc, 0) << host_out;
  EXPECT_EQ(run_out.rfind("exit 0", 0), 0u) << run_out;
  const json r = json::parse(testing::read_file(tmp.file("out/result.json")));
  EXPECT_EQ(r["outcome"], "completed") << r.dump(2);
  EXPECT_NE(r["reason"].get<std::string>().find("QUIT from the external host"), std::string::npos);
  EXPECT_TRUE(r["agreement"].get<bool>());
  EXPECT_TRUE(r["valid"].get<bool>());
  ASSERT_EQ(r["robots"].size(), 3u);
  for (const json& robot : r["robots"]) {
    ASSERT_TRUE(robot["distance_to_target_m"].is_number()) << robot.dump(2);
    EXPECT_LT(robot["distance_to_target_m"].get<double>(), 0.05) << robot.dump(2);
    EXPECT_EQ(robot["start"]["row"], 9) << "the host's LOC placed it";
  }
  const json h = json::parse(testing::read_file(report));
  EXPECT_TRUE(h["arrived"].get<bool>()) << h.dump(2);
  for (const json& robot : h["robots"]) EXPECT_TRUE(robot["moved"].get<bool>()) << robot.dump(2);
}

// An external host that sends QUIT before any BEGIN: the robot never decided, and the run says
// no_decision (exit 6) naming it, not no_agreement (nobody disagreed). The QUIT is one UDP
// datagram to the robot's own address, sent by bash (CONTROL is accepted from anyone here).
TEST(RunEndpoints, QuitBeforeAnyDecisionIsNoDecision) {
  TempDir tmp("cli-ep-early-quit");
  std::string run_out;
  std::thread run([&] {
    const int rc = testing::run_command(
        "cd '" + tmp.str() + "' && '" + arena_binary() +
            "' --log-level warn run --quiet --no-image --host external --robots 1 --targets 1 "
            "--time-limit 60 --udp-port 23530 --tcp-port 23531 --expected-robots 1 "
            "--bind 127.0.0.64-127.0.0.64",
        &run_out);
    run_out = "exit " + std::to_string(rc) + "\n" + run_out;
  });
  // Send QUIT every 0.5 s until the run has ended (its first datagrams may beat the bind).
  const std::string script = tmp.file("quit.sh");
  std::ofstream(script) << "for i in $(seq 1 40); do sleep 0.5\n"
                           "  printf 'CONTROL|127.0.0.1|QUIT' > /dev/udp/127.0.0.64/23530 || true\n"
                           "  [ -f '"
                        << tmp.file("out/result.json")
                        << "' ] && break\n"
                           "done\n";
  std::string send_out;
  testing::run_command("bash '" + script + "' 2>/dev/null", &send_out);
  run.join();
  EXPECT_EQ(run_out.rfind("exit 6", 0), 0u) << run_out;
  const json r = json::parse(testing::read_file(tmp.file("out/result.json")));
  EXPECT_EQ(r["outcome"], "no_decision") << r.dump(2);
  const std::string reason = r["reason"].get<std::string>();
  EXPECT_NE(reason.find("QUIT before every robot decided (0 of 1)"), std::string::npos) << reason;
  EXPECT_NE(reason.find("robot 0 (127.0.0.64)"), std::string::npos) << reason;
}

}  // namespace
}  // namespace garcia::episode
