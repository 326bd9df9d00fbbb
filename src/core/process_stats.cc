#include "core/process_stats.h"

#include <dirent.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace garcia {
namespace {

// The number after `key` ("Threads:", "VmHWM:") in /proc/self/status, or -1.
long status_field(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(key);
  while (std::getline(in, line)) {
    if (line.compare(0, n, key) == 0) return std::strtol(line.c_str() + n, nullptr, 10);
  }
  return -1;
}

}  // namespace

int open_fds() {
  DIR* d = ::opendir("/proc/self/fd");
  if (d == nullptr) return -1;
  int n = 0;
  while (const dirent* e = ::readdir(d)) n += e->d_name[0] != '.' ? 1 : 0;
  ::closedir(d);
  return n - 1;  // the directory's own descriptor
}

int thread_count() {
  return static_cast<int>(status_field("Threads:"));
}

double peak_rss_mb() {
  const long kb = status_field("VmHWM:");
  return kb < 0 ? -1 : static_cast<double>(kb) / 1024.0;
}

void reset_peak_rss() {
  if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
    std::fputs("5", f);
    std::fclose(f);
  }
}

PeakSampler::PeakSampler(std::chrono::milliseconds period) : period_(period) {
  sample();
  thread_ = std::thread([this] {
    while (!stop_) {
      std::this_thread::sleep_for(period_);
      sample();
    }
  });
}

PeakSampler::~PeakSampler() {
  if (thread_.joinable()) stop();
}

void PeakSampler::sample() {
  fds_ = std::max(fds_.load(), open_fds());
  threads_ = std::max(threads_.load(), thread_count());
  ++samples_;
}

ProcessPeaks PeakSampler::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  sample();
  ProcessPeaks p;
  p.fds = fds_;
  p.threads = threads_;
  p.rss_mb = peak_rss_mb();
  p.samples = samples_;
  return p;
}

}  // namespace garcia
