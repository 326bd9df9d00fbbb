// One simulated robot's mind on its own thread: an AgentCore run by the participant loop
// (agents/participant_loop.h) over its net Endpoint and the lockstep gate. It talks only
// through the endpoint and moves only through RobotHardware. QUIT (from the host) or stop()
// ends the thread and closes the endpoint; the process lives on.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "agents/agent_core.h"
#include "agents/participant_loop.h"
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

  void start();              // joins the gate (busy) and starts the thread; once
  void stop();               // ends the thread (without QUIT) and joins it; idempotent
  bool finished() const;     // the thread has ended (QUIT or stop())
  AgentPhase phase() const;  // where its decision round is (a snapshot)
  // A fail (false) or recover (true) event at the clock's time (AgentCore::power_off /
  // power_on); in lockstep call it while the agent is parked (the World's tick callback).
  void set_powered(bool on);
  AgentResult result() const;  // what it did so far (a snapshot)
  // Where it is, cheaply (no copy of the decision records): for a progress line every tick.
  struct Progress {
    AgentPhase phase = AgentPhase::kIdle;         // as phase()
    int decisions = 0;                            // decisions ended so far
    int last_target = -1;                         // the last ended decision's own target (-1: none)
    bool last_arrived = false;                    // the last ended decision's outcome is "arrived"
    net::Cell last_target_cell = kUnsetLocation;  // that target's cell (9999: none)
    double last_motion_end_s = -1;                // when its motion ended (-1: it never moved)
  };
  Progress progress() const;
  const std::string& address() const { return address_; }  // own IPv4
  net::EndpointStats endpoint_stats() const;               // its endpoint's counters
  std::uint64_t failures() const;  // exceptions its core threw (each ended a round "failed")

 private:
  std::string address_;
  const SimClock* clock_;                  // the time of set_powered
  mutable std::mutex mutex_;               // guards core_ (the loop holds it while the core works)
  std::unique_ptr<AgentCore> core_;        // the decision logic
  std::unique_ptr<ParticipantLoop> loop_;  // the thread, the endpoint, the gate
};

}  // namespace garcia::agents
