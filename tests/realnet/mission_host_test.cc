// An external host drives an `on-idle` mission over loopback (docs/missions.md, "An external
// host"): `arena run --host external` with a mission scenario of 3 robots and 5 targets, and the
// raw-socket thesis_host (not the built-in host) sending TAR and BEGIN twice (--rounds 2). The
// mission section of result.json, judged by ground truth, must show every target served and two
// rounds; a host that stops after one round leaves the mission not_reached. No namespaces:
// 127.0.0.120-125 for the robots, 127.0.0.4 for the host, ports 27210-27213.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "../episode/test_support.h"
#include "realnet_paths.h"

namespace realnet {
namespace {

using garcia::episode::testing::read_file;
using garcia::episode::testing::run_command;
using garcia::episode::testing::TempDir;
using nlohmann::json;

// Robots start where the host's LOC puts them (row 9); 5 targets, the first round serves the
// three of row 3 (hungarian on cell distance), the second the two of row 1.
const std::vector<std::pair<int, int>> kStarts = {{9, 1}, {9, 4}, {9, 7}};
const std::vector<std::pair<int, int>> kTargets = {{3, 1}, {3, 4}, {3, 7}, {1, 2}, {1, 6}};

std::string write_scenario(const TempDir& tmp) {
  json robots = json::array(), targets = json::array();
  for (const auto& [r, c] : kStarts) robots.push_back({{"row", r}, {"col", c}});
  for (const auto& [r, c] : kTargets) targets.push_back({{"row", r}, {"col", c}});
  const json scenario = {{"name", "external-on-idle"},
                         {"robots", robots},
                         {"targets", targets},
                         {"allocator", {{"name", "hungarian"}}},
                         {"mission", {{"replan", "on-idle"}}},
                         {"time_limit_s", 600}};
  const std::string path = tmp.file("scenario.json");
  std::ofstream(path) << scenario.dump(2);
  return path;
}

// What one run of `arena run --host external` beside thesis_host --rounds `rounds` left.
struct Ran {
  int host_rc = -1;     // thesis_host's exit status
  std::string run_out;  // "exit N" and arena run's output
  std::string host_out;
  json host;    // thesis_host's report
  json result;  // result.json
};

// Robots on 127.0.0.<first>.. (3 of them), the host on 127.0.0.4, ports `udp` and `udp` + 1.
Ran run_mission(const TempDir& tmp, int rounds, int first, int udp) {
  const std::string scenario = write_scenario(tmp);
  const std::string ports =
      " --udp-port " + std::to_string(udp) + " --tcp-port " + std::to_string(udp + 1);
  const std::string bind = "127.0.0." + std::to_string(first) + "-127.0.0." +
                           std::to_string(first + static_cast<int>(kStarts.size()) - 1);
  Ran out;
  std::thread run([&] {
    const int rc =
        run_command("cd '" + tmp.str() + "' && '" + arena_bin() + "' --log-level warn run '" +
                        scenario + "' --quiet --host external --seed 3 --rtf 3" + ports +
                        " --expected-robots 3 --bind " + bind + " --allow-hosts 127.0.0.4/32",
                    &out.run_out);
    out.run_out = "exit " + std::to_string(rc) + "\n" + out.run_out;
  });
  std::string host_args;
  for (std::size_t i = 0; i < kStarts.size(); ++i) {
    host_args += " --robot 127.0.0." + std::to_string(first + static_cast<int>(i)) + "=" +
                 std::to_string(kStarts[i].first) + "," + std::to_string(kStarts[i].second) + ",N";
  }
  for (const auto& [r, c] : kTargets) {
    host_args += " --target " + std::to_string(r) + "," + std::to_string(c);
  }
  const std::string report = tmp.file("host.json");
  out.host_rc =
      run_command("'" + thesis_host_bin() + "' --ip 127.0.0.4 --broadcast 127.255.255.255" + ports +
                      " --rows 10 --cols 8 --discover-timeout 30 --timeout 150 "
                      "--settle 2.0 --rounds " +
                      std::to_string(rounds) + host_args + " --report '" + report + "'",
                  &out.host_out);
  run.join();
  if (std::filesystem::exists(report)) out.host = json::parse(read_file(report));
  if (std::filesystem::exists(tmp.file("out/result.json"))) {
    out.result = json::parse(read_file(tmp.file("out/result.json")));
  }
  return out;
}

TEST(MissionHostTest, AnExternalHostDrivesAnOnIdleMissionInTwoRounds) {
  TempDir tmp("realnet-mission-host");
  const Ran ran = run_mission(tmp, 2, 120, 27210);
  ASSERT_EQ(ran.host_rc, 0) << ran.host_out << "\n--- arena run\n" << ran.run_out;
  ASSERT_EQ(ran.run_out.rfind("exit 0", 0), 0u) << ran.run_out;
  const json& h = ran.host;
  const json& r = ran.result;

  // The host: two rounds, the second's TAR the two targets nobody stood on after the first.
  ASSERT_EQ(h["rounds"].size(), 2u) << h.dump(2);
  EXPECT_EQ(h["rounds"][0]["targets"].size(), 5u);
  EXPECT_EQ(h["rounds"][0]["reached"].size(), 3u) << h.dump(2);
  EXPECT_EQ(h["rounds"][1]["targets"].size(), 2u) << h.dump(2);
  EXPECT_EQ(h["rounds"][1]["reached"].size(), 2u) << h.dump(2);
  EXPECT_TRUE(h["open_targets"].empty()) << h.dump(2);

  // The run: its tracker judged the scenario's targets from ground truth under the outside host.
  EXPECT_EQ(r["outcome"], "completed") << r["reason"];
  EXPECT_NE(r["reason"].get<std::string>().find("QUIT from the external host"), std::string::npos);
  ASSERT_EQ(r["scenario"]["targets"].size(), kTargets.size()) << "the ground truth is kept";
  const json& m = r["mission"];
  EXPECT_EQ(m["rounds"], 2) << m.dump(2);
  ASSERT_EQ(m["targets"].size(), kTargets.size());
  std::set<std::pair<int, int>> second;
  for (const json& c : h["rounds"][1]["targets"]) second.insert({c[0].get<int>(), c[1].get<int>()});
  double first_round_last = 0, second_round_first = 1e9;
  for (std::size_t j = 0; j < kTargets.size(); ++j) {
    const json& t = m["targets"][j];
    SCOPED_TRACE("target " + std::to_string(j));
    ASSERT_TRUE(t["served_s"].is_number()) << t.dump();
    ASSERT_TRUE(t["served_by"].is_number()) << t.dump();
    EXPECT_GE(t["served_by"].get<int>(), 0);
    EXPECT_LT(t["served_by"].get<int>(), 3);
    const double served = t["served_s"].get<double>();
    if (second.count(kTargets[j])) {
      second_round_first = std::min(second_round_first, served);
    } else {
      first_round_last = std::max(first_round_last, served);
    }
    // The robot that served it ended there, by ground truth, on one of its tasks.
    const json& tasks = m["robots"][t["served_by"].get<std::size_t>()]["tasks"];
    EXPECT_NE(std::find(tasks.begin(), tasks.end(), static_cast<int>(j)), tasks.end())
        << m["robots"].dump();
  }
  EXPECT_LT(first_round_last, second_round_first) << "round 2 served after round 1";
  if (HasFailure()) ADD_FAILURE() << "mission: " << m.dump(2) << "\nhost: " << h.dump(2);
  EXPECT_GT(m["makespan_s"].get<double>(), 0.0);
}

// A host that quits after one round leaves two targets open: the mission says so by ground
// truth (not_reached, exit 7, the open targets named), though every robot obeyed the host.
TEST(MissionHostTest, AHostThatQuitsAfterOneRoundLeavesTheMissionNotReached) {
  TempDir tmp("realnet-mission-host-early");
  const Ran ran = run_mission(tmp, 1, 123, 27212);
  ASSERT_EQ(ran.host_rc, 0) << ran.host_out << "\n--- arena run\n" << ran.run_out;
  ASSERT_EQ(ran.run_out.rfind("exit 7", 0), 0u) << ran.run_out;
  ASSERT_EQ(ran.host["rounds"].size(), 1u) << ran.host.dump(2);
  EXPECT_EQ(ran.host["open_targets"].size(), 2u) << ran.host.dump(2);
  const json& r = ran.result;
  EXPECT_EQ(r["outcome"], "not_reached") << r.dump(2);
  const std::string reason = r["reason"].get<std::string>();
  EXPECT_NE(reason.find("the external host sent QUIT with open targets 3 (1, 2), 4 (1, 6)"),
            std::string::npos)
      << reason;
  EXPECT_EQ(r["mission"]["rounds"], 1);
  int served = 0;
  for (const json& t : r["mission"]["targets"]) served += t["served_s"].is_number() ? 1 : 0;
  EXPECT_EQ(served, 3);
}

}  // namespace
}  // namespace realnet
