// The small interface a participant loop drives (agents/participant_loop.h): the decision
// logic of one protocol participant (a robot's AgentCore, the host's HostCore), fed typed
// messages and clock ticks, queueing what it wants sent. No sockets, no threads.
#pragma once

#include <string>
#include <vector>

#include "agents/agent_config.h"
#include "core/sim_time.h"
#include "net/codec.h"
#include "net/message.h"
#include "net/transport.h"

namespace garcia::agents {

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
  // An exception escaped one of the calls above: end the current round with a recorded
  // failure (`what` says why). Must not throw.
  virtual void on_failure(const std::string& what, SimNanos now) noexcept = 0;
};

}  // namespace garcia::agents
