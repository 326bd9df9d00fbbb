#include "agents/tick_batch.h"

#include <algorithm>
#include <tuple>

namespace garcia::agents {

bool TickBatch::new_tick(SimNanos now) {
  if (now <= last_tick_) return false;
  last_tick_ = now;
  return true;
}

void TickBatch::hold(const std::vector<net::Incoming>& in) {
  held_.insert(held_.end(), in.begin(), in.end());
}

std::vector<net::Incoming> TickBatch::take() {
  std::vector<net::Incoming> out;
  out.swap(held_);
  // Several drains of one tick are merged: order the whole batch, not each drain.
  std::stable_sort(out.begin(), out.end(), [](const net::Incoming& a, const net::Incoming& b) {
    return std::tuple(a.sender, a.transport, a.sequence) <
           std::tuple(b.sender, b.transport, b.sequence);
  });
  return out;
}

}  // namespace garcia::agents
