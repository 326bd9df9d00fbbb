// The descriptor budget of an episode and what it asks of RLIMIT_NOFILE: the estimate, the N a
// limit allows, the plan (keep, raise the soft limit to the hard one, refuse with a message),
// and the plan applied to a child process with lowered limits.
#include "episode/fd_budget.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace garcia::episode {
namespace {

TEST(FdBudget, GrowsByOneParticipantPerRobotPlusTheHost) {
  EXPECT_EQ(fds_needed(0), kFdsBase + kFdsPerParticipant);  // the host alone
  EXPECT_EQ(fds_needed(3), kFdsBase + 4 * kFdsPerParticipant);
  EXPECT_EQ(fds_needed(200) - fds_needed(100), 100 * kFdsPerParticipant);
  EXPECT_EQ(fds_needed(-5), fds_needed(0));
}

TEST(FdBudget, RobotsAllowedIsTheLargestTeamThatFits) {
  for (std::uint64_t limit : {0ull, 10ull, 1024ull, 4096ull, 20000ull, 524288ull}) {
    const int n = robots_allowed(limit);
    if (n > 0) EXPECT_LE(fds_needed(n), limit) << limit;
    EXPECT_GT(fds_needed(n + 1), limit) << limit;
  }
  EXPECT_EQ(robots_allowed(fds_needed(1) - 1), 0);
  EXPECT_EQ(robots_allowed(fds_needed(100)), 100);
  EXPECT_EQ(robots_allowed(1024), 95);  // a default soft limit: (1024 - 64) / 10 - 1
}

TEST(FdBudget, PlanKeepsRaisesOrRefusesNamingTheTeamThatFits) {
  const FdLimitPlan keep = plan_fd_limit(10, 1024, 1024);
  EXPECT_TRUE(keep.ok);
  EXPECT_EQ(keep.raise_to, 0u);

  const FdLimitPlan raise = plan_fd_limit(200, 1024, 524288);
  EXPECT_TRUE(raise.ok);
  EXPECT_EQ(raise.raise_to, 524288u);  // soft up to hard

  const FdLimitPlan refuse = plan_fd_limit(200, 1024, 1024);
  EXPECT_FALSE(refuse.ok);
  EXPECT_NE(refuse.error.find("200 robots need about 2074 open files"), std::string::npos)
      << refuse.error;
  EXPECT_NE(refuse.error.find("the hard limit is 1024, which allows at most 95 robots"),
            std::string::npos)
      << refuse.error;
  EXPECT_NE(refuse.error.find("ulimit -Hn 2074"), std::string::npos) << refuse.error;
}

// Runs `body` in a child with RLIMIT_NOFILE set to soft/hard; returns the child's exit status.
int in_child(rlim_t soft, rlim_t hard, int (*body)()) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    rlimit lim{soft, hard};
    if (::setrlimit(RLIMIT_NOFILE, &lim) != 0) ::_exit(90);
    ::_exit(body());
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(FdBudget, EnsureRaisesTheSoftLimitOrThrows) {
  // 30 robots need 374: soft 200 is raised to the hard 1000.
  EXPECT_EQ(in_child(200, 1000,
                     [] {
                       ensure_fd_limit(30);
                       rlimit lim{};
                       ::getrlimit(RLIMIT_NOFILE, &lim);
                       return lim.rlim_cur == 1000 ? 0 : 1;
                     }),
            0);
  // A team within the soft limit leaves it alone.
  EXPECT_EQ(in_child(500, 1000,
                     [] {
                       ensure_fd_limit(30);
                       rlimit lim{};
                       ::getrlimit(RLIMIT_NOFILE, &lim);
                       return lim.rlim_cur == 500 ? 0 : 1;
                     }),
            0);
  // The hard limit is too low: a runtime_error that names the team the limit allows.
  EXPECT_EQ(in_child(200, 300,
                     [] {
                       try {
                         ensure_fd_limit(50);
                       } catch (const std::runtime_error& e) {
                         const std::string what = e.what();
                         return what.find("allows at most 22 robots") != std::string::npos ? 0 : 2;
                       }
                       return 1;
                     }),
            0);
}

}  // namespace
}  // namespace garcia::episode
