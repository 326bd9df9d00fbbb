// Mixed teams of this project's robots and the thesis's own robot program (Appendix C,
// transcribed in this directory, run as thesis_appserver over loopback stand-ins), under the
// realnet tests' thesis_host, on a 4 x 5 map with robots at (0,0) and (0,4):
//  - targets (2,1), (2,3), (3,2): two AppServers decide together (the ground truth that the
//    peer works), and so does one simulated robot of `arena run --host external` with
//    coupled-selection-thesis beside one AppServer: distinct targets, the same assignment;
//  - targets (1,2), (2,1): both are sqrt(5) from (0,0), so that robot's row starts (and stays)
//    all 0 while the other's climbs to one 1: "needed:2 decided:1" forever, whatever the timing.
//    Two AppServers livelock, and so does the mixed team; our result says it did not converge.
//    (On layouts where rows fill with 1s, the listing's unsynchronized rounds can count two 1s
//    of one robot as "decided:2" and stop, so those are no reliable livelock.)
//  - the converging layout again with our robot keyed under control auth `sign`: its PREF and
//    LOC carry tags the AppServer ignores, the AppServer's and the host's untagged messages are
//    accepted and counted (docs/security.md).
// Real time (the listing sleeps in seconds): RESOURCE_LOCK thesis_peers. Ports 25300-25399,
// and 34100-34101 for the keyed team.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../episode/test_support.h"

namespace {

using garcia::episode::testing::read_file;
using garcia::episode::testing::run_command;
using garcia::episode::testing::TempDir;
using nlohmann::json;

const char* kConverging = "--target 2,1 --target 2,3 --target 3,2";
const char* kLivelocking = "--target 1,2 --target 2,1";

// One AppServer on `ip` (ports udp/udp+1), started after `delay_s`, until QUIT or `limit_s`;
// its stdout+stderr in `log`.
std::thread appserver(const std::string& ip, int udp, const std::string& log, int limit_s,
                      double delay_s = 0) {
  return std::thread([=] {
    std::string out;
    run_command("sleep " + std::to_string(delay_s) + "; THESIS_BIND=" + ip + " THESIS_UDP_PORT=" +
                    std::to_string(udp) + " THESIS_TCP_PORT=" + std::to_string(udp + 1) +
                    " THESIS_GARCIA_STEP_MS=20 timeout " + std::to_string(limit_s) + " '" +
                    THESIS_APPSERVER + "' > '" + log + "' 2>&1",
                &out);
  });
}

// thesis_host at `host_ip` driving the two robots for `watch_s` after BEGIN, then QUIT. It
// waits for two beacons of each robot first: a robot started after another misses that one's
// first beacon, and robots only learn of each other from what they hear.
void host(int udp, const std::string& host_ip, const std::string& a, const std::string& b,
          const std::string& targets, int watch_s, const std::string& report) {
  std::string out;
  run_command("'" + std::string(THESIS_HOST) + "' --ip " + host_ip +
                  " --broadcast 127.255.255.255 --udp-port " + std::to_string(udp) +
                  " --tcp-port " + std::to_string(udp + 1) + " --rows 4 --cols 5 --robot " + a +
                  "=0,0,N --robot " + b + "=0,4,N " + targets +
                  " --beacons 2 --discover-timeout 40 --gap 0.3 --timeout " +
                  std::to_string(watch_s) + " --report '" + report + "'",
              &out);
}

// What one AppServer printed: its matrix after the last iteration ("Iteration Final"; empty if
// it never left its loop) and every "needed:N decided:D" line.
struct ListingRun {
  std::vector<std::vector<float>> final_matrix;  // rows: others as learnt, itself last
  std::vector<std::pair<int, int>> counts;       // (needed, decided) per iteration
  std::string text;                              // the whole log
  int own_target() const { return first_one(final_matrix.back()); }
  static int first_one(const std::vector<float>& row) {
    for (size_t j = 0; j < row.size(); ++j)
      if (row[j] == 1.0f) return static_cast<int>(j);
    return -1;
  }
};

ListingRun parse_listing(const std::string& log) {
  ListingRun r;
  r.text = read_file(log);
  std::istringstream in(r.text);
  std::string line;
  bool in_final = false;
  const std::regex counts(R"(needed:(\d+) decided:(\d+))");
  const std::regex row(R"(^\s*\d+\|(.*)\|\s*$)");
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, counts)) {
      r.counts.emplace_back(std::stoi(m[1]), std::stoi(m[2]));
    } else if (line.find("Iteration Final") != std::string::npos) {
      in_final = true;
      r.final_matrix.clear();
    } else if (in_final && std::regex_match(line, m, row)) {
      std::vector<float> values;
      std::istringstream cells(m[1].str());
      std::string cell;
      while (std::getline(cells, cell, '|')) values.push_back(std::stof(cell));
      r.final_matrix.push_back(values);
    } else if (in_final && line.find("waiting for garcia") != std::string::npos) {
      in_final = false;
    }
  }
  return r;
}

// `arena run --host external` with one robot at `ip`, beside one AppServer; exit status. With
// max_iterations > 0 the scenario names the allocator and its limit (--allocator would reset
// the scenario's parameters); otherwise --allocator coupled-selection-thesis, as a user types it.
int arena_run(const TempDir &tmp, int udp, const std::string &ip, int max_iterations,
              std::string *out, const std::string &extra = "") {
  std::string allocator = "--allocator coupled-selection-thesis";
  std::ofstream scenario(tmp.file("scenario.json"));
  scenario << R"({"robots": [{"row": 0, "col": 0}], "targets": [{"row": 2, "col": 1}])";
  if (max_iterations > 0) {
    scenario << R"(, "allocator": {"name": "coupled-selection-thesis", "params": )"
             << R"({"max_iterations": )" << max_iterations << "}}";
    allocator.clear();
  }
  scenario << "}";
  scenario.close();
  return run_command("cd '" + tmp.str() + "' && '" + std::string(GARCIA_BINARY_DIR) +
                         "/arena' --log-level info run scenario.json --no-image --host external "
                         "--robots 1 --expected-robots 2 " +
                         allocator + " --seed 3 --rtf 2 --time-limit 200 --udp-port " +
                         std::to_string(udp) + " --tcp-port " + std::to_string(udp + 1) +
                         " --bind " + ip + "-" + ip + " --allow-hosts 127.0.0.80/28" + extra,
                     out);
}

TEST(ThesisPeers, TwoAppServersDecideOnTheConvergingLayout) {
  TempDir tmp("thesis-pair");
  std::thread a = appserver("127.0.0.81", 25300, tmp.file("a.log"), 70);
  std::thread b = appserver("127.0.0.82", 25300, tmp.file("b.log"), 70, 0.5);
  host(25300, "127.0.0.80", "127.0.0.81", "127.0.0.82", kConverging, 12, tmp.file("h.json"));
  a.join();
  b.join();
  const ListingRun ra = parse_listing(tmp.file("a.log")), rb = parse_listing(tmp.file("b.log"));
  ASSERT_EQ(ra.final_matrix.size(), 2u) << ra.text;
  ASSERT_EQ(rb.final_matrix.size(), 2u) << rb.text;
  ASSERT_FALSE(ra.counts.empty());
  EXPECT_EQ(ra.counts.back(), std::make_pair(2, 2)) << ra.text;
  EXPECT_EQ(rb.counts.back(), std::make_pair(2, 2)) << rb.text;
  // Distinct targets, and each one's view of the other is the other's own choice.
  EXPECT_GE(ra.own_target(), 0);
  EXPECT_GE(rb.own_target(), 0);
  EXPECT_NE(ra.own_target(), rb.own_target());
  EXPECT_EQ(ListingRun::first_one(ra.final_matrix[0]), rb.own_target());
  EXPECT_EQ(ListingRun::first_one(rb.final_matrix[0]), ra.own_target());
  // The stand-in Garcia saw the robot drive.
  EXPECT_NE(ra.text.find("garcia-standin: pose"), std::string::npos);
}

TEST(ThesisPeers, TwoAppServersLivelockOnTheOtherLayout) {
  TempDir tmp("thesis-pair-ll");
  std::thread a = appserver("127.0.0.83", 25310, tmp.file("a.log"), 70);
  std::thread b = appserver("127.0.0.84", 25310, tmp.file("b.log"), 70, 0.5);
  host(25310, "127.0.0.80", "127.0.0.83", "127.0.0.84", kLivelocking, 12, tmp.file("h.json"));
  a.join();
  b.join();
  for (const std::string log : {"a.log", "b.log"}) {
    const ListingRun r = parse_listing(tmp.file(log));
    EXPECT_TRUE(r.final_matrix.empty()) << r.text;
    ASSERT_GE(r.counts.size(), 4u) << r.text;
    EXPECT_EQ(r.counts.back(), std::make_pair(2, 1)) << r.text;
  }
}

// One AppServer on `theirs` and one robot of ours on `ours` (with `extra` arena options) on
// the converging layout: both decide, on distinct targets, with the same assignment. Returns
// our result.json.
json mixed_team_decides(const TempDir &tmp, int udp, const std::string &ours,
                        const std::string &theirs, const std::string &extra) {
  std::thread a = appserver(theirs, udp, tmp.file("a.log"), 80);
  std::string run_out;
  std::thread run([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // after the AppServer
    const int rc = arena_run(tmp, udp, ours, 0, &run_out, extra);
    run_out = "exit " + std::to_string(rc) + "\n" + run_out;
  });
  host(udp, "127.0.0.80", ours, theirs, kConverging, 14, tmp.file("h.json"));
  run.join();
  a.join();
  const ListingRun listing = parse_listing(tmp.file("a.log"));
  EXPECT_EQ(listing.final_matrix.size(), 2u) << listing.text << run_out;
  if (listing.final_matrix.size() != 2u) return json();
  EXPECT_EQ(listing.counts.back(), std::make_pair(2, 2)) << listing.text;
  // The AppServer saw preferences, not distances, in our row of its matrix.
  EXPECT_EQ(listing.text.find("2.23607"), std::string::npos) << listing.text;
  const json r = json::parse(read_file(tmp.file("out/result.json")));
  EXPECT_EQ(r["outcome"], "completed") << r.dump(2) << run_out;
  EXPECT_EQ(r["robots"].size(), 1u);
  const json &ours_r = r["robots"][0];
  EXPECT_TRUE(ours_r["target"].is_number()) << ours_r.dump(2);
  if (!ours_r["target"].is_number()) return r;
  const int our_target = ours_r["target"].get<int>();
  EXPECT_NE(our_target, listing.own_target()) << "each robot a distinct target";
  EXPECT_GE(listing.own_target(), 0);
  // The same assignment on both: the AppServer's row for us is our choice, and our view of the
  // AppServer (logged by the agent) is its own choice.
  EXPECT_EQ(ListingRun::first_one(listing.final_matrix[0]), our_target) << listing.text;
  std::smatch m;
  const std::string peer = std::regex_replace(theirs, std::regex(R"(\.)"), R"(\.)");
  EXPECT_TRUE(std::regex_search(run_out, m, std::regex(peer + R"(->t(-?\d+))"))) << run_out;
  if (m.size() > 1) EXPECT_EQ(std::stoi(m[1]), listing.own_target()) << run_out;
  EXPECT_LT(ours_r["distance_to_target_m"].get<double>(), 0.05) << ours_r.dump(2);
  return r;
}

TEST(ThesisPeers, MixedTeamDecidesAndAgrees) {
  TempDir tmp("thesis-mixed");
  const json r = mixed_team_decides(tmp, 25320, "127.0.0.85", "127.0.0.86", "");
  EXPECT_FALSE(r.contains("messages") && r["messages"].contains("auth")) << "unkeyed: no auth";
}

TEST(ThesisPeers, MixedTeamUnderSignDecidesAndAgrees) {
  TempDir tmp("thesis-mixed-sign");
  std::ofstream(tmp.file("team.key"))
      << "k1 9f8e7d6c5b4a39281706f5e4d3c2b1a09f8e7d6c5b4a39281706f5e4d3c2b1a0\n";
  const json r = mixed_team_decides(tmp, 34100, "127.0.0.89", "127.0.0.90",
                                    " --control-key team.key --control-auth sign");
  ASSERT_TRUE(r.contains("messages")) << r.dump(2);
  const json &auth = r["messages"]["auth"];
  EXPECT_EQ(auth["mode"], "sign") << auth.dump();
  EXPECT_EQ(auth["refused"], 0) << auth.dump();
  // The host's MAP/LOC/TAR/BEGIN and the AppServer's LOC/PREF came untagged and were taken.
  EXPECT_GE(auth["untagged"].get<int>(), 4) << auth.dump();
}

TEST(ThesisPeers, MixedTeamLivelocksWhereAppServersDo) {
  TempDir tmp("thesis-mixed-ll");
  std::thread a = appserver("127.0.0.88", 25330, tmp.file("a.log"), 80);
  std::string run_out;
  std::thread run([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // after the AppServer
    const int rc = arena_run(tmp, 25330, "127.0.0.87", 6, &run_out);
    run_out = "exit " + std::to_string(rc) + "\n" + run_out;
  });
  host(25330, "127.0.0.80", "127.0.0.87", "127.0.0.88", kLivelocking, 14, tmp.file("h.json"));
  run.join();
  a.join();
  const ListingRun listing = parse_listing(tmp.file("a.log"));
  EXPECT_TRUE(listing.final_matrix.empty()) << listing.text;
  ASSERT_GE(listing.counts.size(), 4u) << listing.text << run_out;
  EXPECT_EQ(listing.counts.back(), std::make_pair(2, 1)) << listing.text;
  EXPECT_EQ(run_out.rfind("exit 6", 0), 0u) << run_out;
  const json r = json::parse(read_file(tmp.file("out/result.json")));
  EXPECT_EQ(r["outcome"], "no_decision") << r.dump(2);
  const std::string reason = r["reason"].get<std::string>();
  EXPECT_NE(reason.find("did not converge"), std::string::npos) << reason;
  EXPECT_NE(reason.find("needed:2 decided:1"), std::string::npos) << reason;
  EXPECT_EQ(r["robots"][0]["decision_outcome"], "not-converged");
  EXPECT_TRUE(r["robots"][0]["target"].is_null()) << "a robot that did not converge stays put";
}

}  // namespace
