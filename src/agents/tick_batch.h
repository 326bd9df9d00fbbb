// Bulk-synchronous message delivery for lockstep runs (docs/architecture.md, "Time").
//
// A message that arrives during tick t is acknowledged to the clock at once (so the World may
// advance) but handed to the agent only at the start of tick t+1, together with everything
// else that arrived during tick t, in a fixed order (sender address, transport, per-sender
// arrival sequence). What an agent does in a tick then depends only on what was sent in the
// previous tick, never on which thread ran first. In realtime mode messages pass straight
// through.
//
// A new tick is recognised from the clock, not from the tick eventfd: the World advances the
// clock before it signals anyone, so a message from tick t+1 can reach us before our own
// eventfd does, but never before the clock shows t+1.
#pragma once

#include <vector>

#include "core/sim_time.h"
#include "net/endpoint.h"

namespace garcia::agents {

class TickBatch {
 public:
  explicit TickBatch(bool lockstep, SimNanos start) : lockstep_(lockstep), last_tick_(start) {}
  bool lockstep() const { return lockstep_; }  // batching on?
  // True (once) when the clock has moved past the last tick seen: a new tick has begun.
  bool new_tick(SimNanos now);
  // Lockstep: keep messages drained now for the next tick. Realtime: not used.
  void hold(const std::vector<net::Incoming>& in);
  // The messages of the previous tick, in the fixed order; empties the batch.
  std::vector<net::Incoming> take();
  bool pending() const { return !held_.empty(); }  // messages held for the next tick

 private:
  bool lockstep_;                    // batching on (lockstep clock)
  SimNanos last_tick_;               // sim time of the last tick handled
  std::vector<net::Incoming> held_;  // arrived since that tick
};

}  // namespace garcia::agents
