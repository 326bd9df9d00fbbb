// A few threads that run the same job over indices 0..n-1 (a tiled world's tiles, stepped at
// once); the calling thread works too. Jobs must not throw. With one thread it is a loop.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace garcia {

class StepPool {
 public:
  explicit StepPool(int threads);  // threads in all, the caller's included (>= 1)
  ~StepPool();
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;

  // Calls f(i) once for every i in [0, n), on any of the threads; returns when all are done.
  void run(int n, const std::function<void(int)>& f);
  int threads() const { return static_cast<int>(workers_.size()) + 1; }  // as constructed

 private:
  void work();                                     // a worker's loop
  void drain(std::unique_lock<std::mutex>& lock);  // take indices until none is left

  std::mutex mu_;                                  // guards everything below
  std::condition_variable wake_;                   // a new job or quit
  std::condition_variable idle_;                   // a worker finished its share
  const std::function<void(int)>* job_ = nullptr;  // the running job
  int n_ = 0;                                      // its indices
  int next_ = 0;                                   // next index to take
  int running_ = 0;                                // workers still on the job
  std::uint64_t generation_ = 0;                   // jobs started so far
  bool quit_ = false;                              // the destructor runs
  std::vector<std::thread> workers_;               // threads - 1 of them
};

}  // namespace garcia
