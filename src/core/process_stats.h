// What this process holds, read from /proc/self (Linux): open file descriptors, threads and
// peak resident memory; and a sampler thread that keeps the peaks of the first two while a
// run goes on (they rise and fall: one-shot TCP connections, agent threads).
//
//   PeakSampler s(std::chrono::milliseconds(20));   // starts sampling
//   ... run ...
//   ProcessPeaks p = s.stop();                      // p.fds, p.threads, p.rss_mb
#pragma once

#include <atomic>
#include <chrono>
#include <thread>

namespace garcia {

int open_fds();         // entries of /proc/self/fd now (-1 if unreadable)
int thread_count();     // "Threads:" of /proc/self/status now (-1 if unreadable)
double peak_rss_mb();   // "VmHWM:" of /proc/self/status, MB (the process's peak so far)
void reset_peak_rss();  // start VmHWM afresh (writes 5 to /proc/self/clear_refs; may fail)

struct ProcessPeaks {
  int fds = 0;        // most descriptors open at a sample
  int threads = 0;    // most threads at a sample
  double rss_mb = 0;  // VmHWM at stop(): the peak resident set since the last reset
  int samples = 0;    // how many samples were taken
};

class PeakSampler {
 public:
  explicit PeakSampler(std::chrono::milliseconds period);  // samples now, then every period
  ~PeakSampler();                                          // stop() if still running
  PeakSampler(const PeakSampler&) = delete;
  PeakSampler& operator=(const PeakSampler&) = delete;
  ProcessPeaks stop();  // joins the thread (a last sample first) and returns the peaks

 private:
  void sample();
  std::chrono::milliseconds period_;
  std::atomic<bool> stop_{false};
  std::atomic<int> fds_{0}, threads_{0}, samples_{0};
  std::thread thread_;
};

}  // namespace garcia
