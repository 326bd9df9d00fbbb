// The small interface a participant loop drives (agents/participant_loop.h): the decision
// logic of one protocol participant (a robot's AgentCore, the host's HostCore), fed typed
// messages and clock ticks, queueing what it wants sent. No sockets, no threads.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "agents/agent_config.h"
#include "core/sim_time.h"
#include "net/codec.h"
#include "net/message.h"
#include "net/transport.h"

namespace garcia::agents {

inline constexpr SimNanos kNoTickNeeded = INT64_MAX;  // TickNeed::at: not before an event

// When on_tick next has work if no message comes first (a message always wakes the loop).
struct TickNeed {
  SimNanos at = 0;       // the first sim time on_tick may act; 0: the next tick
  bool on_body = false;  // and at the first tick after its body reports a finished behaviour
};

// What a loop drives. Every call is made with the owner's core mutex held.
class Participant {
 public:
  virtual ~Participant() = default;
  virtual void start(SimNanos now) = 0;  // first actions (a beacon); timers from `now`
  virtual void on_message(const net::Message& m, net::Transport via, SimNanos now) = 0;
  virtual void on_tick(SimNanos now) = 0;               // timers, body completion
  virtual std::vector<Outgoing> take_outbox() = 0;      // messages queued since the last call
  virtual net::ParseContext parse_context() const = 0;  // limits for what arrives next
  virtual bool finished() const = 0;                    // the loop should end (QUIT)
  // Lockstep: the loop parks until then, so the World does not wake it for ticks at which
  // on_tick would do nothing. Must be conservative; the default is every tick.
  virtual TickNeed tick_need() const { return {}; }
  // An exception escaped one of the calls above: end the current round with a recorded
  // failure (`what` says why). Must not throw.
  virtual void on_failure(const std::string& what, SimNanos now) noexcept = 0;
};

}  // namespace garcia::agents
