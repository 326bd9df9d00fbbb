// File descriptors an episode needs, and the process limit (RLIMIT_NOFILE) that must allow
// them. Every participant (each robot and the built-in host) holds its sockets and event fds
// for the whole run, and a few more for the moment it sends or reads a one-shot TCP message:
//
//   ensure_fd_limit(200);   // raises the soft limit to the hard one if 200 robots need it;
//                           // throws std::runtime_error saying which N fit and how to raise it
#pragma once

#include <cstdint>
#include <string>

namespace garcia::episode {

// Per participant: UDP socket, TCP listening socket, epoll fd, TCP read-timeout timerfd,
// wake eventfd, lockstep tick eventfd (6 for the whole run), plus the one-shot TCP client
// socket while it sends and connections its server has accepted but not yet read to EOF.
constexpr std::uint64_t kFdsPerParticipant = 10;
// The process itself: stdio, the message log, the renderer, libraries, plugin workers' sockets.
constexpr std::uint64_t kFdsBase = 64;

// Descriptors an episode of `robots` robots and its host may hold at once (an upper estimate).
std::uint64_t fds_needed(int robots);
// The largest team whose fds_needed fits in `limit` (0 if not even one robot fits).
int robots_allowed(std::uint64_t limit);

// What to do about the limit for `robots`: keep it, raise the soft limit to the hard one, or
// refuse with a message (which N the hard limit allows, and `ulimit -n`). Pure: no system call.
struct FdLimitPlan {
  bool ok = true;              // the run can have its descriptors (after raising, if raise_to)
  std::uint64_t raise_to = 0;  // new soft limit; 0: leave the limit as it is
  std::string error;           // why not, when !ok
};
FdLimitPlan plan_fd_limit(int robots, std::uint64_t soft, std::uint64_t hard);

// Applies plan_fd_limit to this process (getrlimit / setrlimit of RLIMIT_NOFILE). Throws
// std::runtime_error with the plan's message when the hard limit is too low or the system
// refuses to raise the soft one.
void ensure_fd_limit(int robots);

}  // namespace garcia::episode
