// Descriptor, thread and memory figures of this process, and the sampler that keeps their
// peaks while something opens and closes them.
#include "core/process_stats.h"

#include <gtest/gtest.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace garcia {
namespace {

using namespace std::chrono_literals;

std::vector<int> open_eventfds(int n) {
  std::vector<int> fds;
  for (int i = 0; i < n; ++i) fds.push_back(::eventfd(0, EFD_CLOEXEC));
  return fds;
}

void close_all(const std::vector<int>& fds) {
  for (int fd : fds) ::close(fd);
}

TEST(ProcessStats, CountsOpenDescriptorsAndThreads) {
  const int fds = open_fds();
  ASSERT_GE(fds, 3);  // stdio at least
  const std::vector<int> more = open_eventfds(25);
  EXPECT_EQ(open_fds(), fds + 25);
  close_all(more);
  EXPECT_EQ(open_fds(), fds);

  // ThreadSanitizer's runtime starts a thread of its own with the process's first thread (and
  // keeps it): one thread started and joined first, so the count below sees only ours.
  std::thread([] {}).join();
  const int threads = thread_count();
  ASSERT_GE(threads, 1);
  std::atomic<bool> go{false};
  std::vector<std::thread> ts;
  for (int i = 0; i < 3; ++i)
    ts.emplace_back([&] {
      while (!go) std::this_thread::sleep_for(1ms);
    });
  EXPECT_EQ(thread_count(), threads + 3);
  go = true;
  for (auto& t : ts) t.join();
  EXPECT_GT(peak_rss_mb(), 0.0);
}

TEST(ProcessStats, SamplerKeepsThePeakOfDescriptorsOpenedAndClosedWhileItRan) {
  const int base = open_fds();
  PeakSampler sampler(5ms);
  std::this_thread::sleep_for(20ms);
  const std::vector<int> burst = open_eventfds(40);
  std::this_thread::sleep_for(60ms);  // several samples see them
  close_all(burst);
  std::this_thread::sleep_for(20ms);
  const ProcessPeaks p = sampler.stop();
  EXPECT_GE(p.fds, base + 40);
  EXPECT_LT(open_fds(), base + 40);
  EXPECT_GE(p.threads, 2);  // this one and the sampler's
  EXPECT_GE(p.samples, 5);
  EXPECT_GT(p.rss_mb, 0.0);
}

}  // namespace
}  // namespace garcia
