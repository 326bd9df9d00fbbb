// `arena bench episode` (src/cli/bench_episode.cc) prints the scale figures of a run, and
// `arena run` handles the open-file limit itself (src/episode/fd_budget.h): raises a low soft
// limit, refuses a hard limit too low for the team naming the N it allows. The limits are set
// by the shell (`ulimit`) for the child only. Ports 27310-27329.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "../episode/test_support.h"

namespace garcia::episode {
namespace {

using testing::TempDir;

using testing::arena_binary;

TEST(BenchEpisode, PrintsDecisionEpisodeMessagesThreadsFdsAndMemory) {
  TempDir tmp("cli-bench-episode");
  std::string out;
  const int rc = testing::run_command("cd '" + tmp.str() + "' && '" + arena_binary() +
                                          "' --log-level warn bench episode --robots 4 "
                                          "--repeat 1 --udp-port 27310 --tcp-port 27311",
                                      &out);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("open-40x40, 4 robots, 4 targets, hungarian"), std::string::npos) << out;
  std::smatch m;
  const std::regex run(
      R"(run 1: completed; decision ([0-9.]+) s wall \(([0-9.]+) s sim\); episode ([0-9.]+) s wall )"
      R"(for ([0-9.]+) s sim = ([0-9.]+)x real time; ([0-9]+) messages \((.*)\); peak ([0-9]+) )"
      R"(threads, ([0-9]+) open fds, ([0-9]+) MB resident)");
  ASSERT_TRUE(std::regex_search(out, m, run)) << out;
  const double decision_wall = std::stod(m[1]), episode_wall = std::stod(m[3]);
  EXPECT_GT(decision_wall, 0);
  EXPECT_LT(decision_wall, episode_wall);
  EXPECT_GT(std::stod(m[2]), 0);  // the decision takes a few ticks
  EXPECT_GT(std::stod(m[5]), 0);
  // Every robot asks every other WHERE: 4 x 3 of them, among the types.
  EXPECT_NE(m[7].str().find("12 Q.WHERE"), std::string::npos) << m[7];
  EXPECT_GE(std::stoi(m[8]), 6) << "4 agent threads, the host's and the World's";
  EXPECT_GE(std::stoi(m[9]), 5 * 6) << "each participant holds 6 descriptors";
  EXPECT_GT(std::stoi(m[10]), 10);
  EXPECT_NE(out.find("median: decision"), std::string::npos) << out;
}

// A keyed run's cost is measured the same way: the team completes under control auth.
TEST(BenchEpisode, TakesTheControlKey) {
  TempDir tmp("cli-bench-episode-key");
  const std::string key = tmp.file("team.key");
  ASSERT_EQ(testing::run_command("printf 'k1 %s\\n' " + std::string(64, 'a') + " > '" + key +
                                     "' && chmod 600 '" + key + "'",
                                 nullptr),
            0);
  std::string out;
  const int rc = testing::run_command("cd '" + tmp.str() + "' && '" + arena_binary() +
                                          "' --log-level warn bench episode --repeat 1 "
                                          "--control-key '" + key +
                                          "' --udp-port 27320 --tcp-port 27321",
                                      &out);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("run 1: completed;"), std::string::npos) << out;
}

TEST(BenchEpisode, ARunCutOffBeforeTheDecisionSaysSoInsteadOfATimeOfZero) {
  TempDir tmp("cli-bench-episode-cut");
  std::string out;
  const int rc = testing::run_command("cd '" + tmp.str() + "' && '" + arena_binary() +
                                          "' --log-level error bench episode --robots 4 "
                                          "--repeat 1 --time-limit 0.02 --udp-port 27316 "
                                          "--tcp-port 27317",
                                      &out);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("run 1: time_limit; no decision (not every robot decided); episode"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("median: no decision, episode"), std::string::npos) << out;
  EXPECT_EQ(out.find("decision 0.000"), std::string::npos) << out;
}

TEST(RunFdLimit, AHardLimitTooLowForTheTeamExitsOneNamingWhatFits) {
  TempDir tmp("cli-fd-refuse");
  std::string out;
  const int rc = testing::run_command(
      "cd '" + tmp.str() + "' && ulimit -n 300 && '" + arena_binary() +
          "' run --arena open-40x40 --robots 50 --targets 50 --quiet --no-image "
          "--udp-port 27312 --tcp-port 27313",
      &out);
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("50 robots need about 574 open files"), std::string::npos) << out;
  EXPECT_NE(out.find("the hard limit is 300, which allows at most 22 robots"), std::string::npos)
      << out;
  EXPECT_NE(out.find("ulimit -Hn 574"), std::string::npos) << out;
}

TEST(RunFdLimit, ALowSoftLimitIsRaisedAndTheRunGoesOn) {
  // 30 robots hold about 200 descriptors: a soft limit of 150 alone would fail their sockets.
  TempDir tmp("cli-fd-raise");
  std::string out;
  const int rc = testing::run_command(
      "cd '" + tmp.str() + "' && ulimit -S -n 150 && '" + arena_binary() +
          "' --log-level warn run --arena open-10x10 --robots 30 --targets 30 --time-limit 2 "
          "--quiet --no-image --udp-port 27314 --tcp-port 27315",
      &out);
  EXPECT_TRUE(rc == 0 || rc == 3) << rc << ": " << out;  // completed, or the time limit
  EXPECT_NE(out.find("30 robots, 30 targets"), std::string::npos) << out;
}

}  // namespace
}  // namespace garcia::episode
