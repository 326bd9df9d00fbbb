// One simulated robot's mind on its own thread: an AgentCore driven by a poll loop over its
// net Endpoint (UDP socket + TCP server) and the lockstep gate's tick eventfd (DESIGN.md, "A
// workable shape"). It talks only through the endpoint and moves only through RobotHardware.
//
// Per wake-up: consume the tick (if any), drain the endpoint at the current sim time, hand each
// message to the core, run the core's timers on a tick, send what the core queued, mark the
// messages handled (after their replies are counted in flight), then park on the gate.
// QUIT (from the host) or stop() ends the thread and closes the endpoint; the process lives on.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>

#include "agents/agent_core.h"
#include "core/lockstep_gate.h"
#include "core/sim_clock.h"
#include "net/endpoint.h"

namespace garcia::agents {

class RobotAgent {
 public:
  // Opens the endpoint now (throws std::runtime_error if it cannot bind, std::invalid_argument
  // on a bad config). endpoint.address is forced to config.address and endpoint.format to
  // config.format. `registry`, `body`, `clock`, `gate` (may be null: no lockstep) and the
  // services must outlive the agent.
  RobotAgent(AgentConfig config, net::EndpointConfig endpoint, net::EndpointServices services,
             const alloc::AllocatorRegistry& registry, RobotHardware& body, const SimClock& clock,
             LockstepGate* gate, Rng rng);
  ~RobotAgent();  // stop() and join
  RobotAgent(const RobotAgent&) = delete;
  RobotAgent& operator=(const RobotAgent&) = delete;

  void start();                // joins the gate (busy) and starts the thread; once
  void stop();                 // ends the thread (without QUIT) and joins it; idempotent
  bool finished() const;       // the thread has ended (QUIT or stop())
  AgentPhase phase() const;    // where its decision round is (a snapshot)
  AgentResult result() const;  // what it did so far (a snapshot)
  const std::string& address() const { return address_; }  // own IPv4
  net::EndpointStats endpoint_stats() const;               // its endpoint's counters

 private:
  void run();               // the thread body
  void pump(SimNanos now);  // send the core's outbox

  std::string address_;
  std::unique_ptr<AgentCore> core_;  // guarded by mutex_ (the thread holds it while working)
  std::unique_ptr<net::Endpoint> endpoint_;  // closed when the thread ends
  net::EndpointStats final_stats_;           // its counters at that moment
  const SimClock& clock_;
  LockstepGate* gate_;
  LockstepGate::ParticipantId gate_id_ = -1;
  int wake_fd_ = -1;  // eventfd: stop() wakes the poll loop
  std::atomic<bool> stop_{false};
  std::atomic<bool> finished_{false};
  mutable std::mutex mutex_;
  std::thread thread_;
};

}  // namespace garcia::agents
