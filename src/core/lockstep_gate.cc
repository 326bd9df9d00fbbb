#include "core/lockstep_gate.h"

#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/log.h"

namespace garcia {

LockstepGate::LockstepGate(Options options) : options_(options) {
  if (!(options_.rtf > 0)) {
    throw std::invalid_argument("realtime factor must be > 0 (got " + std::to_string(options_.rtf) +
                                "); use e.g. --rtf 1");
  }
}

LockstepGate::~LockstepGate() {
  for (auto& p : participants_) {
    if (p.event_fd >= 0) ::close(p.event_fd);
  }
}

LockstepGate::ParticipantId LockstepGate::join(std::string name) {
  int fd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (fd < 0) throw std::runtime_error(std::string("eventfd: ") + std::strerror(errno));
  std::lock_guard<std::mutex> lock(mutex_);
  Participant p;
  p.name = std::move(name);
  p.event_fd = fd;
  p.active = true;
  participants_.push_back(std::move(p));
  ++busy_;  // a participant starts busy
  return static_cast<ParticipantId>(participants_.size() - 1);
}

void LockstepGate::leave(ParticipantId id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Participant& p = participants_.at(static_cast<size_t>(id));
  if (p.active && !p.parked) --busy_;
  p.active = false;
  cv_.notify_all();
}

int LockstepGate::tick_fd(ParticipantId id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return participants_.at(static_cast<size_t>(id)).event_fd;
}

void LockstepGate::consume_tick(ParticipantId id) {
  int fd = tick_fd(id);
  std::uint64_t value = 0;
  // Non-blocking: EAGAIN just means no tick was pending.
  [[maybe_unused]] ssize_t n = ::read(fd, &value, sizeof value);
}

void LockstepGate::park(ParticipantId id) {
  park_until(id, 0, false);
}

void LockstepGate::park_until(ParticipantId id, SimNanos wake_at, bool watch) {
  std::lock_guard<std::mutex> lock(mutex_);
  Participant& p = participants_.at(static_cast<size_t>(id));
  if (p.active && !p.parked) --busy_;
  p.parked = true;
  p.wake_at = wake_at;
  p.watch = watch;
  if (quiescent_locked()) cv_.notify_all();
}

void LockstepGate::set_waker(ParticipantId id, std::function<bool()> waker) {
  std::lock_guard<std::mutex> lock(mutex_);
  participants_.at(static_cast<size_t>(id)).waker = std::move(waker);
}

void LockstepGate::request_tick(ParticipantId id) {
  std::lock_guard<std::mutex> lock(mutex_);
  participants_.at(static_cast<size_t>(id)).requested = true;  // kept across a park_until
}

void LockstepGate::unpark(ParticipantId id) {
  std::lock_guard<std::mutex> lock(mutex_);
  Participant& p = participants_.at(static_cast<size_t>(id));
  if (p.active && p.parked) ++busy_;
  p.parked = false;
}

void LockstepGate::message_sent(int count) {
  std::lock_guard<std::mutex> lock(mutex_);
  in_flight_ += count;
}

void LockstepGate::message_handled(int count) {
  std::lock_guard<std::mutex> lock(mutex_);
  in_flight_ -= count;
  // After a watchdog reset a late message can drive the count below zero: clamp.
  if (in_flight_ < 0) in_flight_ = 0;
  if (quiescent_locked()) cv_.notify_all();
}

bool LockstepGate::quiescent_locked() const {
  // O(1): park() and message_handled() ask this for every participant and message.
  return in_flight_ <= 0 && busy_ == 0;
}

std::string LockstepGate::busy_names_locked() const {
  constexpr int kNamed = 5;  // a 100-robot start lists five, then counts the rest
  std::ostringstream who;
  int n = 0;
  for (const auto& p : participants_) {
    if (!p.active || p.parked) continue;
    if (n++ < kNamed) who << " '" << p.name << "'";
  }
  if (n > kNamed) who << " and " << n - kNamed << " more";
  return who.str();
}

bool LockstepGate::await_quiescence() {
  if (options_.mode == ClockMode::kRealtime) return true;
  std::unique_lock<std::mutex> lock(mutex_);
  // The watchdog is for a message lost in transit, not for a tick that is slow: while messages
  // are still being handled or participants still park, the count moves, and the World keeps
  // waiting. A busy participant is computing (or hung): it is waited for, never forced past,
  // for a forced tick would change what it does; only stuck_after without any progress ends
  // the run. With nobody busy, a whole period without a change forces the tick.
  auto still = std::chrono::milliseconds(0);  // time without progress while someone is busy
  auto next_note = std::chrono::milliseconds(10000);
  for (;;) {
    const std::int64_t in_flight = in_flight_;
    const int busy = busy_;
    if (cv_.wait_for(lock, options_.watchdog, [&] { return shutdown_ || quiescent_locked(); })) {
      return true;
    }
    if (in_flight_ != in_flight || busy_ != busy) {  // progress: start counting afresh
      still = std::chrono::milliseconds(0);
      next_note = std::chrono::milliseconds(10000);
      continue;
    }
    if (busy_ == 0) break;  // nobody busy, a counted message never came: lost in transit
    still += options_.watchdog;
    if (options_.stuck_after.count() > 0 && still >= options_.stuck_after) {
      stuck_ = busy_names_locked();
      GARCIA_LOG(kError, "clock") << "lockstep: busy without progress for " << still.count()
                                  << " ms:" << stuck_ << "; ending the run";
      shutdown_locked();
      return false;
    }
    if (still >= next_note) {
      GARCIA_LOG(kWarn, "clock") << "lockstep: still waiting after " << still.count()
                                 << " ms for" << busy_names_locked() << " (it is busy; the run "
                                 << "ends if it makes no progress for " << options_.stuck_after.count()
                                 << " ms)";
      next_note += std::chrono::milliseconds(10000);
    }
  }
  GARCIA_LOG(kWarn, "clock") << "lockstep watchdog: no progress towards quiescence for "
                             << options_.watchdog.count() << " ms (in flight " << in_flight_
                             << ", nobody busy); forcing the tick and forgetting in-flight messages";
  in_flight_ = 0;
  ++stats_.watchdog_fires;
  return false;
}

void LockstepGate::release_tick(SimNanos now) {
  if (options_.mode == ClockMode::kRealtime) {
    auto wall_now = std::chrono::steady_clock::now();
    if (!wall_started_) {
      wall_start_ = wall_now;
      wall_started_ = true;
    }
    auto due = wall_start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(to_seconds(now) / options_.rtf));
    if (due > wall_now) {
      std::this_thread::sleep_until(due);
    } else {
      std::lock_guard<std::mutex> lock(mutex_);
      stats_.lag_s = std::chrono::duration<double>(wall_now - due).count();
    }
  }
  std::vector<int> wake;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.ticks;
    wake.reserve(participants_.size());
    const bool everyone = options_.mode == ClockMode::kRealtime;
    for (auto& p : participants_) {
      if (!p.active) continue;
      const bool due = everyone || !p.parked || p.requested || p.wake_at <= now ||
                       (p.watch && p.waker && p.waker());
      if (!due) continue;  // parked until later: not woken, not waited for
      if (p.parked) ++busy_;
      p.parked = false;
      p.wake_at = 0;
      p.watch = false;
      p.requested = false;
      wake.push_back(p.event_fd);
    }
  }
  // Signalled outside the lock: each woken thread unparks at once, and must not find the gate
  // still held by this loop. The fds stay open until the gate is destroyed.
  const std::uint64_t one = 1;
  for (const int fd : wake) [[maybe_unused]] ssize_t n = ::write(fd, &one, sizeof one);
}

void LockstepGate::shutdown() {
  std::lock_guard<std::mutex> lock(mutex_);
  shutdown_locked();
}

std::string LockstepGate::stuck() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stuck_;
}

void LockstepGate::shutdown_locked() {
  shutdown_ = true;
  const std::uint64_t one = 1;
  for (auto& p : participants_) {
    if (p.event_fd >= 0) [[maybe_unused]]
      ssize_t n = ::write(p.event_fd, &one, sizeof one);
  }
  cv_.notify_all();
}

bool LockstepGate::is_shut_down() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return shutdown_;
}

LockstepGate::Stats LockstepGate::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Stats s = stats_;
  s.in_flight = in_flight_;
  s.busy = busy_;
  return s;
}

}  // namespace garcia
