// The one simulated clock of a run. The World advances it; agents, the net layer and the
// host read it from any thread.
#pragma once

#include <atomic>

#include "core/sim_time.h"

namespace garcia {

class SimClock {
 public:
  SimNanos now() const { return now_.load(std::memory_order_acquire); }  // current sim time
  double now_s() const { return to_seconds(now()); }                     // same, in seconds
  void advance_to(SimNanos t) { now_.store(t, std::memory_order_release); }  // World only

 private:
  std::atomic<SimNanos> now_{0};  // ns since the start of the run
};

}  // namespace garcia
