// `arena agent` option errors through the binary, without root (src/cli/agent_command.cc): each
// bad option exits non-zero with a message naming it, before any socket is used, and never
// hangs (every run is under `timeout`, and exit 124 = it hung). Loopback 127.0.71.x; the few
// cases that get as far as binding use ports 24400-24409.
#include <gtest/gtest.h>

#include <string>

#include "../episode/test_support.h"

namespace garcia::episode {
namespace {

using testing::arena_binary;

// `arena agent <args>` under a 20 s timeout; returns the exit status, fills *out.
int agent(const std::string& args, std::string* out) {
  return testing::run_command("timeout 20 '" + arena_binary() + "' --log-level warn agent " + args, out);
}

// Options that are fine on their own (an unprivileged loopback address and ports).
const std::string kGood =
    "--address 127.0.71.10 --broadcast 127.255.255.255 --udp-port 24400 --tcp-port 24401 "
    "--body none --time-limit 1 --rtf 20";

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(AgentCommand, BadAddressIsRefused) {
  std::string out;
  for (const char* a :
       {"999.1.2.3", "not-an-address", "127.0.71", "255.255.255.255", "0.0.0.0", "224.0.0.1"}) {
    const int rc = agent(std::string("--address ") + a + " --start 1 1", &out);
    EXPECT_NE(rc, 0) << a;
    EXPECT_NE(rc, 124) << a << " hung";
    EXPECT_TRUE(has(out, std::string("--address '") + a + "'")) << a << ": " << out;
  }
  const int rc = agent("--start 1 1", &out);  // --address is required
  EXPECT_NE(rc, 0);
  EXPECT_NE(rc, 124);
  EXPECT_TRUE(has(out, "--address")) << out;
}

TEST(AgentCommand, BadBroadcastIsRefused) {
  std::string out;
  int rc = agent("--address 127.0.71.10 --broadcast 10.0.0.255 --start 1 1", &out);
  EXPECT_EQ(rc, 1);
  EXPECT_TRUE(has(out, "--broadcast 10.0.0.255 does not reach 127.0.71.10")) << out;
  rc = agent("--address 127.0.71.10 --broadcast nonsense --start 1 1", &out);
  EXPECT_EQ(rc, 1);
  EXPECT_TRUE(has(out, "--broadcast")) << out;
  EXPECT_TRUE(has(out, "nonsense")) << out;
}

TEST(AgentCommand, StartNeedsTwoValues) {
  std::string out;
  int rc = agent("--address 127.0.71.10 --start 3", &out);
  EXPECT_NE(rc, 0);
  EXPECT_NE(rc, 124);
  EXPECT_TRUE(has(out, "--start")) << out;
  rc = agent("--address 127.0.71.10 --start 3 4 5", &out);  // one too many
  EXPECT_NE(rc, 0);
  EXPECT_NE(rc, 124);
}

TEST(AgentCommand, StartOutsideTheMapIsRefusedForEitherBody) {
  std::string out;
  for (const char* body : {"none", "sim"}) {
    const int rc = agent(std::string("--address 127.0.71.10 --start 99 99 --body ") + body, &out);
    EXPECT_EQ(rc, 1) << body << ": " << out;
    EXPECT_TRUE(has(out, "99")) << body << ": " << out;
    EXPECT_TRUE(has(out, "outside")) << body << ": " << out;
  }
}

TEST(AgentCommand, UnknownBodyIsRefused) {
  std::string out;
  const int rc = agent("--address 127.0.71.10 --start 1 1 --body hovercraft", &out);
  EXPECT_NE(rc, 0);
  EXPECT_NE(rc, 124);
  EXPECT_TRUE(has(out, "--body")) << out;
  EXPECT_TRUE(has(out, "hovercraft")) << out;
}

TEST(AgentCommand, BadParamIsRefused) {
  std::string out;
  for (const char* p : {"novalue", "=3"}) {
    const int rc = testing::run_command("timeout 20 '" + arena_binary() + "' --log-level warn agent " +
                                            kGood + " --start 1 1 --param '" + p + "'",
                                        &out);
    EXPECT_EQ(rc, 1) << p << ": " << out;
    EXPECT_TRUE(has(out, std::string("--param '") + p + "': write key=value")) << out;
  }
}

// A parameter the allocator does not know must stop the robot at start-up, not when it first
// decides (by then it has told the team it is there, and the team waits on it).
TEST(AgentCommand, UnknownAllocatorParameterIsRefusedAtStartup) {
  std::string out;
  const int rc =
      testing::run_command("timeout 20 '" + arena_binary() + "' --log-level warn agent " + kGood +
                               " --start 1 1 --allocator hungarian --param colour=red",
                           &out);
  EXPECT_NE(rc, 0) << out;
  EXPECT_NE(rc, 124) << "hung";
  EXPECT_TRUE(has(out, "colour")) << out;
}

TEST(AgentCommand, UnknownAllocatorIsRefusedAtStartup) {
  std::string out;
  const int rc = testing::run_command("timeout 20 '" + arena_binary() + "' --log-level warn agent " +
                                          kGood + " --start 1 1 --allocator telepathy",
                                      &out);
  EXPECT_NE(rc, 0) << out;
  EXPECT_NE(rc, 124) << "hung";
  EXPECT_TRUE(has(out, "telepathy")) << out;
}

// The good options on their own run and end at the time limit (so the refusals above are
// about the one bad option each, not about the rest).
TEST(AgentCommand, GoodOptionsRunToTheTimeLimit) {
  std::string out;
  const int rc = testing::run_command(
      "timeout 20 '" + arena_binary() + "' --log-level warn agent " + kGood + " --start 1 1", &out);
  EXPECT_EQ(rc, 0) << out;
}

}  // namespace
}  // namespace garcia::episode
