#include "physics/step_pool.h"

#include <stdexcept>

namespace garcia {

StepPool::StepPool(int threads) {
  if (threads < 1 || threads > 256) {
    throw std::invalid_argument("physics threads must be 1 to 256 (got " + std::to_string(threads) +
                                ")");
  }
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

StepPool::~StepPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    quit_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void StepPool::drain(std::unique_lock<std::mutex>& lock) {
  while (next_ < n_) {
    const int i = next_++;
    const std::function<void(int)>& f = *job_;
    lock.unlock();
    f(i);
    lock.lock();
  }
}

void StepPool::run(int n, const std::function<void(int)>& f) {
  if (workers_.empty() || n <= 1) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
  std::unique_lock<std::mutex> lock(mu_);
  job_ = &f;
  n_ = n;
  next_ = 0;
  running_ = static_cast<int>(workers_.size());
  ++generation_;
  wake_.notify_all();
  drain(lock);
  idle_.wait(lock, [this] { return running_ == 0; });
  job_ = nullptr;
}

void StepPool::work() {
  std::uint64_t seen = 0;
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    wake_.wait(lock, [&] { return quit_ || generation_ != seen; });
    if (quit_) return;
    seen = generation_;
    drain(lock);
    if (--running_ == 0) idle_.notify_one();
  }
}

}  // namespace garcia
