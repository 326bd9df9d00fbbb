// An episode in which every robot has quit ends at once with the reason, not at its time limit
// (src/episode/episode_rig.cc): the default scenario under the realtime clock with a 300 s
// limit, and a program (this test) that sends CONTROL|127.0.0.2|QUIT by TCP from the host's
// address to each of the three robots, as in the report that found it. Ports 35020-35039
// (tests/port_blocks.cmake), loopback only.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "../episode/test_support.h"

namespace garcia::episode {
namespace {

using nlohmann::json;
using testing::TempDir;
using Clock = std::chrono::steady_clock;

// One-shot TCP from `from` (any port) to to:port carrying `text`; true when it was accepted
// and written (false while the robot does not listen yet).
bool send_tcp(const char* from, const char* to, int port, const std::string& text) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in src{};
  src.sin_family = AF_INET;
  ::inet_pton(AF_INET, from, &src.sin_addr);
  sockaddr_in dst{};
  dst.sin_family = AF_INET;
  dst.sin_port = htons(static_cast<std::uint16_t>(port));
  ::inet_pton(AF_INET, to, &dst.sin_addr);
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&src), sizeof src) == 0 &&
                  ::connect(fd, reinterpret_cast<sockaddr*>(&dst), sizeof dst) == 0 &&
                  ::send(fd, text.data(), text.size(), MSG_NOSIGNAL) ==
                      static_cast<ssize_t>(text.size());
  ::close(fd);
  return ok;
}

TEST(RunEarlyEnd, EveryRobotQuitEndsTheRunAtOnceWithTheReason) {
  TempDir tmp("cli-early-end");
  const std::string out_dir = tmp.file("out");
  std::string run_out;
  int rc = -1;
  const auto started = Clock::now();
  std::thread run([&] {
    rc = testing::run_command("cd '" + tmp.str() + "' && '" + std::string(GARCIA_BINARY_DIR) +
                                  "/arena' --log-level warn run --quiet --no-image --clock "
                                  "realtime --time-limit 300 --udp-port 35020 --tcp-port 35021",
                              &run_out);
  });
  // Each robot gets one QUIT as soon as it listens (it binds within the first second).
  const char* robots[] = {"127.0.0.10", "127.0.0.11", "127.0.0.12"};
  int quit_sent = 0;
  for (const char* r : robots) {
    while (Clock::now() - started < std::chrono::seconds(30)) {
      if (send_tcp("127.0.0.2", r, 35021, "CONTROL|127.0.0.2|QUIT")) {
        ++quit_sent;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  run.join();
  const double wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  ASSERT_EQ(quit_sent, 3) << run_out;
  // Before the fix the run went on to its 300 s limit (exit 3). The three robots quit before
  // or while driving: no decision (6) or not reached (7), whichever the QUITs met.
  EXPECT_TRUE(rc == 6 || rc == 7) << "exit " << rc << "\n" << run_out;
  EXPECT_LT(wall_s, 60.0) << run_out;
  const json r = json::parse(testing::read_file(out_dir + "/result.json"));
  EXPECT_LT(r["sim_time_s"].get<double>(), 60.0) << r.dump(2);
  const std::string reason = r["reason"].get<std::string>();
  EXPECT_EQ(reason.rfind("every robot had finished at ", 0), 0u) << reason;
  for (const char* addr : robots) {
    EXPECT_NE(reason.find(std::string("(") + addr + "): QUIT from 127.0.0.2 at "),
              std::string::npos)
        << reason;
  }
  EXPECT_EQ(reason.find("time limit"), std::string::npos) << reason;
  EXPECT_NE(run_out.find(reason), std::string::npos) << run_out;  // the terminal says it too
}

}  // namespace
}  // namespace garcia::episode
