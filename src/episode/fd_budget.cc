#include "episode/fd_budget.h"

#include <sys/resource.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace garcia::episode {

std::uint64_t fds_needed(int robots) {
  const std::uint64_t participants = static_cast<std::uint64_t>(robots < 0 ? 0 : robots) + 1;
  return kFdsBase + participants * kFdsPerParticipant;
}

int robots_allowed(std::uint64_t limit) {
  if (limit < fds_needed(1)) return 0;
  const std::uint64_t n = (limit - kFdsBase) / kFdsPerParticipant - 1;  // minus the host
  return n > 1'000'000 ? 1'000'000 : static_cast<int>(n);
}

FdLimitPlan plan_fd_limit(int robots, std::uint64_t soft, std::uint64_t hard) {
  FdLimitPlan plan;
  const std::uint64_t need = fds_needed(robots);
  if (need <= soft) return plan;
  if (need <= hard) {
    plan.raise_to = hard;
    return plan;
  }
  plan.ok = false;
  plan.error = std::to_string(robots) + " robots need about " + std::to_string(need) +
               " open files (" + std::to_string(kFdsPerParticipant) + " per robot and host, " +
               std::to_string(kFdsBase) + " for the process), but the hard limit is " +
               std::to_string(hard) + ", which allows at most " +
               std::to_string(robots_allowed(hard)) + " robots; raise it (as root: `ulimit -Hn " +
               std::to_string(need) + "`, or LimitNOFILE / nofile in limits.conf) and run again";
  return plan;
}

void ensure_fd_limit(int robots) {
  rlimit lim{};
  if (::getrlimit(RLIMIT_NOFILE, &lim) != 0) {
    throw std::runtime_error(std::string("cannot read the open-file limit: ") +
                             std::strerror(errno));
  }
  const std::uint64_t soft = lim.rlim_cur == RLIM_INFINITY ? UINT64_MAX : lim.rlim_cur;
  const std::uint64_t hard = lim.rlim_max == RLIM_INFINITY ? UINT64_MAX : lim.rlim_max;
  const FdLimitPlan plan = plan_fd_limit(robots, soft, hard);
  if (!plan.ok) throw std::runtime_error(plan.error);
  if (plan.raise_to == 0) return;
  lim.rlim_cur = plan.raise_to == UINT64_MAX ? RLIM_INFINITY : plan.raise_to;
  if (::setrlimit(RLIMIT_NOFILE, &lim) != 0) {
    throw std::runtime_error(
        std::to_string(robots) + " robots need about " + std::to_string(fds_needed(robots)) +
        " open files; the soft limit is " + std::to_string(soft) + " (at most " +
        std::to_string(robots_allowed(soft)) +
        " robots) and raising it failed: " + std::strerror(errno) + "; raise it with `ulimit -n " +
        std::to_string(fds_needed(robots)) + "` and run again");
  }
}

}  // namespace garcia::episode
