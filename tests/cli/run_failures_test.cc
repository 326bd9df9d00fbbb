// Tests of `arena run`'s exit status 5 ("failed": a valid scenario that could not run) through
// the binary: its UDP or TCP port held by another program (a socket of this test) ends the run
// at once with exit 5 and a message naming the endpoint and the port; `run --help` documents it.
// Ports 35000-35019 (tests/port_blocks.cmake), loopback only.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "../episode/test_support.h"

namespace garcia::episode {
namespace {

using testing::TempDir;

using testing::arena_binary;

// A socket of `type` bound to 0.0.0.0:port without SO_REUSEADDR (and listening, for TCP), as
// another program holding the port would be; closed by the destructor.
class HeldPort {
 public:
  HeldPort(int type, int port) : fd_(::socket(AF_INET, type, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    ok_ = fd_ >= 0 && ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
          (type != SOCK_STREAM || ::listen(fd_, 4) == 0);
  }
  ~HeldPort() {
    if (fd_ >= 0) ::close(fd_);
  }
  HeldPort(const HeldPort&) = delete;
  HeldPort& operator=(const HeldPort&) = delete;
  bool ok() const { return ok_; }  // the port is held

 private:
  int fd_;
  bool ok_ = false;
};

// `arena run` of the default scenario on udp/tcp in `tmp`; returns the exit status.
int run_default(const TempDir& tmp, int udp, int tcp, std::string* out) {
  return testing::run_command("cd '" + tmp.str() + "' && '" + arena_binary() +
                                  "' --log-level warn run --quiet --no-image --udp-port " +
                                  std::to_string(udp) + " --tcp-port " + std::to_string(tcp),
                              out);
}

TEST(RunFailures, ATcpPortHeldByAnotherProgramExitsFiveNamingIt) {
  TempDir tmp("cli-held-tcp");
  const HeldPort held(SOCK_STREAM, 35001);
  ASSERT_TRUE(held.ok()) << "the test could not hold TCP port 35001";
  std::string out;
  EXPECT_EQ(run_default(tmp, 35000, 35001, &out), 5) << out;
  EXPECT_NE(out.find("episode failed: could not run: "), std::string::npos) << out;
  EXPECT_NE(out.find("cannot listen on TCP 127.0.0.2:35001"), std::string::npos) << out;
  EXPECT_NE(out.find("Address already in use"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out/result.json")));
}

TEST(RunFailures, AUdpPortHeldByAnotherProgramExitsFiveNamingIt) {
  TempDir tmp("cli-held-udp");
  const HeldPort held(SOCK_DGRAM, 35010);
  ASSERT_TRUE(held.ok()) << "the test could not hold UDP port 35010";
  std::string out;
  EXPECT_EQ(run_default(tmp, 35010, 35011, &out), 5) << out;
  EXPECT_NE(out.find("episode failed: could not run: the host (127.0.0.2): cannot bind UDP "
                     "0.0.0.0:35010"),
            std::string::npos)
      << out;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out/result.json")));
}

TEST(RunFailures, TheSameRunOnFreePortsCompletes) {
  // The control: nothing but the held port made the runs above fail.
  TempDir tmp("cli-free-ports");
  std::string out;
  EXPECT_EQ(run_default(tmp, 35002, 35003, &out), 0) << out;
  EXPECT_TRUE(std::filesystem::exists(tmp.file("out/result.json")));
}

TEST(RunFailures, HelpDocumentsExitFive) {
  std::string out;
  ASSERT_EQ(testing::run_command("'" + arena_binary() + "' run --help", &out), 0) << out;
  EXPECT_NE(out.find("5 failed: could not run (a UDP or TCP port held by another program"),
            std::string::npos)
      << out;
}

}  // namespace
}  // namespace garcia::episode
