// The host (AppController) on its own thread: a HostCore run by the participant loop
// (agents/participant_loop.h) over its net Endpoint and, in a simulated run, the lockstep gate
// (it is a gate participant like every agent). Other threads (the console, the episode) call
// its commands; they take effect at once in the core and are sent by the host thread.
//
// Time: with a SimClock the host reads simulated time (and wakes on ticks if there is a gate);
// without one (the interactive console against real endpoints) it reads the wall clock since
// construction and wakes every 10 ms.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <mutex>

#include "agents/host_core.h"
#include "agents/participant_loop.h"
#include "core/lockstep_gate.h"
#include "core/sim_clock.h"
#include "net/endpoint.h"

namespace garcia::agents {

class HostController {
 public:
  // Opens the endpoint now (endpoint.address is the host's address). Throws
  // std::runtime_error if it cannot bind. `clock` and `gate` may be null (see above); the
  // services must outlive the controller.
  HostController(net::EndpointConfig endpoint, net::EndpointServices services,
                 const SimClock* clock, LockstepGate* gate);
  ~HostController();  // stop() and join
  HostController(const HostController&) = delete;
  HostController& operator=(const HostController&) = delete;

  void start();  // joins the gate and starts the thread; once
  void stop();   // ends the thread and joins it; idempotent

  // Runs `fn` on the core under the lock (any thread); what it queues is sent by the host
  // thread right after. Exceptions from `fn` (bad input) reach the caller.
  void with_core(const std::function<void(HostCore&, SimNanos now)>& fn);
  // A copy of the core's state (robots, map, targets, script phase), any thread.
  HostCore snapshot() const;
  SimNanos now() const;                                    // the host's current time
  const std::string& address() const { return address_; }  // own IPv4
  const net::EndpointConfig& endpoint_config() const { return loop_->endpoint_config(); }
  net::EndpointStats endpoint_stats() const { return loop_->endpoint_stats(); }  // counters

 private:
  std::string address_;
  const SimClock* clock_;
  std::chrono::steady_clock::time_point wall_start_;
  mutable std::mutex mutex_;  // guards core_
  HostCore core_;
  std::unique_ptr<ParticipantLoop> loop_;  // the thread, the endpoint, the gate
};

}  // namespace garcia::agents
