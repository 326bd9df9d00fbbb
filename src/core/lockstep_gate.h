// The gate between the World thread and the in-process agent threads (docs/architecture.md,
// "Time").
//
// lockstep: the World may advance one control tick only when every participant is parked
// (nothing left to do at the current simulated time) and no message between in-process
// endpoints is in flight. A wall-clock watchdog (logged) stops a lost datagram from freezing
// the run: when nobody is busy and a counted message has not arrived for a whole period, the
// tick is forced. A participant that is busy is never forced past, however long it computes
// (a forced tick would change the run's result); one busy with no progress for stuck_after
// ends the run: the gate shuts down and stuck() names it. realtime: the World is paced at rtf times the wall clock; parking is not waited for.
//
// Protocol for a participant (an agent thread):
//   id = gate.join("robot 0");           // starts busy
//   loop: poll(socket fds + gate.tick_fd(id));
//         if tick_fd readable: gate.consume_tick(id), run due timers;
//         handle every readable message, then gate.message_handled() for each counted one;
//         gate.park(id);                  // nothing more to do now
//         (or gate.park_until(id, t, watch): nothing until sim time t, see below)
//   gate.leave(id);
// A participant with nothing to do for a while (an idle robot until its next beacon, a robot
// driving open loop until its body reports) parks until a sim time: the World then does not
// signal its tick fd until that time, or until its waker says yes after a tick's physics, or
// request_tick(). A message still wakes it through its own poll. Lockstep only: in realtime
// every tick is signalled to everyone.
// Protocol for a sender to an in-process endpoint: gate.message_sent(k) BEFORE the send, k the
// number of in-process receivers that will get a copy; if the send fails, message_handled(k).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "core/clock_mode.h"
#include "core/sim_time.h"

namespace garcia {

class LockstepGate {
 public:
  using ParticipantId = int;  // index handed out by join()

  struct Options {
    ClockMode mode = ClockMode::kLockstep;     // lockstep (default) or realtime
    double rtf = 1.0;                          // realtime: sim seconds per wall second
    std::chrono::milliseconds watchdog{2000};  // lockstep: a message lost in transit: the
                                               // longest wait before forcing a tick
    std::chrono::milliseconds stuck_after{120000};  // lockstep: a busy participant without
                                                    // progress this long ends the run
  };

  struct Stats {
    std::uint64_t ticks = 0;           // ticks released
    std::uint64_t watchdog_fires = 0;  // ticks forced by the watchdog
    std::int64_t in_flight = 0;        // messages counted and not yet handled
    int busy = 0;                      // active participants not parked, now
    double lag_s = 0;                  // realtime: how far the World fell behind (wall s)
  };

  explicit LockstepGate(Options options);
  ~LockstepGate();
  LockstepGate(const LockstepGate&) = delete;
  LockstepGate& operator=(const LockstepGate&) = delete;

  const Options& options() const { return options_; }  // as constructed

  // --- participant side (any thread) ---
  ParticipantId join(std::string name);  // register a participant; it starts busy
  void leave(ParticipantId id);          // unregister (thread ends); no longer waited for
  int tick_fd(ParticipantId id) const;   // eventfd, readable once a tick has been released
  void consume_tick(ParticipantId id);   // clear tick_fd's readiness
  void park(ParticipantId id);           // nothing more to do at the current sim time
  // Nothing more to do before sim time `wake_at` (0: the next tick); with `watch`, also wake at
  // the first tick after which the participant's waker returns true.
  void park_until(ParticipantId id, SimNanos wake_at, bool watch);
  // Called by release_tick on the World thread, under the gate's lock, for a participant
  // parked with `watch` (e.g. "my body has finished a behaviour"). Must not call the gate.
  void set_waker(ParticipantId id, std::function<bool()> waker);
  void request_tick(ParticipantId id);  // signal it at the next tick whatever it parked until
  void unpark(ParticipantId id);        // busy again without a tick (rarely needed)
  void message_sent(int count = 1);     // count in-flight messages (before sending)
  void message_handled(int count = 1);  // a counted message was handled (or lost)

  // --- World side (one thread) ---
  // lockstep: block until quiescent or the watchdog fires (then log and return false).
  // realtime: return true at once. Returns true also after shutdown().
  bool await_quiescence();
  // Publish that a tick happened at sim time `now`: every participant due at `now` (realtime:
  // every participant) is marked busy and its tick_fd signalled; one parked until later stays
  // parked. realtime: first sleep until the wall clock reaches now / rtf.
  void release_tick(SimNanos now);
  void shutdown();            // stop waiting for anyone, wake everyone
  bool is_shut_down() const;  // shutdown() was called (or a participant was stuck)
  // The participants that were busy without progress for stuck_after ("'robot 3'"), after
  // which the gate shut down; empty while nobody was.
  std::string stuck() const;

  Stats stats() const;  // counters, for the result file and logs

 private:
  struct Participant {
    std::string name;             // for watchdog messages
    int event_fd = -1;            // signalled on every tick
    bool active = false;          // joined and not left
    bool parked = false;          // nothing more to do at the current time
    SimNanos wake_at = 0;         // parked: the first tick time it is due (0: the next tick)
    bool watch = false;           // parked: also due when `waker` says so
    bool requested = false;       // request_tick(): due at the next tick
    std::function<bool()> waker;  // set_waker
  };
  bool quiescent_locked() const;  // all active parked and nothing in flight
  std::string busy_names_locked() const;  // " 'a' 'b'" of the busy ones (five, then a count)
  void shutdown_locked();                 // shutdown() with the lock held

  Options options_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<Participant> participants_;
  std::int64_t in_flight_ = 0;
  int busy_ = 0;  // active participants not parked
  bool shutdown_ = false;
  std::string stuck_;  // stuck(): who was busy without progress for stuck_after
  Stats stats_;
  std::chrono::steady_clock::time_point wall_start_;
  bool wall_started_ = false;
};

}  // namespace garcia
