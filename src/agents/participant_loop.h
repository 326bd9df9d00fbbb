// The one poll loop that runs every protocol participant on its own thread: a robot agent, the
// host controller and the standalone `arena agent` process (docs/architecture.md, "The
// participant loop"). It owns the participant's net Endpoint, a wake eventfd and its place at
// the lockstep gate, and drives a Participant (the decision logic, no sockets or threads).
//
// Per wake-up: unpark, consume the tick if one came, then
//   lockstep: at a new tick hand the core what arrived during the last one (TickBatch order),
//             run its timers; drain what is readable now and hold it for the next tick,
//             acknowledging it to the clock at once;
//   realtime: drain, hand each message over, run the timers if a tick (or 10 ms) passed;
// send what the core queued (outside the core's mutex), mark what was drained handled after
// its replies are counted in flight, refresh the parse limits, park. An exception thrown by
// the core (an allocator, a plugin, a planner) is caught here and handed back to the core as
// a failure of its round; the thread goes on. On exit the endpoint is closed (in-flight
// messages to it are un-counted) and the gate is left, so the clock never waits for it.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "agents/participant.h"
#include "agents/tick_batch.h"
#include "core/lockstep_gate.h"
#include "core/sim_time.h"
#include "net/endpoint.h"

namespace garcia::agents {

struct LoopOptions {
  std::string name;               // for logs and the gate, e.g. "agent 127.0.0.10"
  std::string log_tag = "agent";  // log channel
  std::function<SimNanos()> now;  // the participant's clock (required)
  LockstepGate* gate = nullptr;   // null: no gate; the loop wakes every 10 ms of wall time
  // Lockstep: asked by the World after a tick's physics while the core parks with
  // TickNeed::on_body (e.g. "the body has results"); runs on the World thread. May be empty.
  std::function<bool()> waker;
};

class ParticipantLoop {
 public:
  // `core` and `core_mutex` must outlive the loop. Throws std::runtime_error if the wake
  // eventfd cannot be made.
  ParticipantLoop(Participant& core, std::mutex& core_mutex,
                  std::unique_ptr<net::Endpoint> endpoint, LoopOptions options);
  ~ParticipantLoop();  // stop() and join
  ParticipantLoop(const ParticipantLoop&) = delete;
  ParticipantLoop& operator=(const ParticipantLoop&) = delete;

  void start();           // joins the gate (busy), starts the core now, then the thread; once
  void stop();            // ends the thread and joins it; idempotent, any thread
  void wake();            // another thread changed the core: send its outbox now
  void request_tick();    // the World changed the core: run on_tick at the next tick
  bool finished() const;  // the thread has ended (the core finished, stop(), a fatal error)
  net::EndpointStats endpoint_stats() const;  // counters (also after exit)
  const net::EndpointConfig& endpoint_config() const { return config_; }  // as opened
  std::uint64_t failures() const { return failures_; }  // exceptions caught from the core

 private:
  void run();                          // the thread body
  void step(bool ticked, bool ready);  // one wake-up's work (ready: the endpoint is readable)
  void pump();                         // send the outbox, refresh parse limits
  void guarded(const std::function<void()>& f, SimNanos now);  // core call, exceptions caught

  Participant& core_;
  std::mutex& core_mutex_;
  std::unique_ptr<net::Endpoint> endpoint_;  // guarded by endpoint_mutex_; reset on exit
  net::EndpointConfig config_;               // the endpoint's config (kept after it closes)
  net::EndpointStats final_stats_;           // its counters when it closed
  LoopOptions options_;
  LockstepGate::ParticipantId gate_id_ = -1;
  int wake_fd_ = -1;
  std::unique_ptr<TickBatch> batch_;  // bulk-synchronous delivery (lockstep gate only)
  std::atomic<bool> stop_{false};
  std::atomic<bool> finished_{false};
  std::atomic<std::uint64_t> failures_{0};
  mutable std::mutex endpoint_mutex_;
  std::thread thread_;
};

}  // namespace garcia::agents
