// How a robot decides who takes which target, as one object per family of algorithms: the
// robot core (agents/agent_core.h) runs the round's common part (BEGIN, MAP/LOC/TAR, WHERE,
// PREF, WHAT) and hands the decision to its DecisionStrategy, which talks to the team and ends
// in a target to drive to (RobotContext::drive_to) or an outcome (RobotContext::end_round).
// Built-in families (agents/strategy_registry.h): centralized one-shot, routes, synchronous
// XPREF/BID rounds, and the thesis's Appendix C PREF iterations. Each keeps its own state.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "agents/round_state.h"
#include "alloc/cost_matrix.h"
#include "alloc/registry.h"
#include "core/rng.h"
#include "net/message.h"

namespace garcia::agents {

// What a strategy may use of the robot it decides for. AgentCore implements it; every call is
// made on the robot's thread, inside one of the strategy's own calls.
class RobotContext {
 public:
  virtual const AgentConfig& config() const = 0;                // the robot's configuration
  virtual const alloc::AllocatorRegistry& registry() const = 0;  // allocators by name
  virtual std::map<std::string, Peer>& peers() = 0;              // every robot heard of
  virtual bool in_round() const = 0;                             // a round is running
  virtual Round& round() = 0;                                    // it (only when in_round())
  virtual AgentPhase phase() const = 0;                          // where the round is
  virtual void set_phase(AgentPhase p) = 0;                      // e.g. kRounds, kServing
  virtual void send(const std::string& to, net::Body body) = 0;  // one message by TCP
  virtual void broadcast(net::Body body) = 0;                    // one UDP broadcast
  virtual void set_own_pref(net::QueryPref pref) = 0;  // what WHAT is answered with now
  // The peer's last PREF as a row of m values by the strategy's pref_row (cached), or null.
  virtual const std::vector<double>* peer_row(const Peer& peer, int m) const = 0;
  virtual std::vector<double> own_target_costs() const = 0;  // PREF values (pref_costs.h)
  virtual Rng& tiebreak_rng() = 0;                            // the PREF's tie-break amounts
  virtual const plan::Planner& planner() const = 0;           // the robot's motion planner
  virtual std::optional<net::ControlLoc> location() const = 0;  // own LOC, if known
  // The decision gave this robot `target` (an index into the round's targets): drive there.
  virtual void drive_to(int target, SimNanos now) = 0;
  // The round ends with `outcome` ("no-target", "failed", ...): recorded, back to idle.
  virtual void end_round(const std::string& outcome, const std::string& detail,
                         SimNanos now) = 0;
  // Routes: one task of the round is done; its record is kept and the round goes on.
  virtual void record_leg(const DecisionRecord& rec) = 0;
  virtual void reset_motion() = 0;                // routes: a new leg's motion starts afresh
  // Consensus: drive to `target` instead, from where the robot is (moving: its behaviours are
  // flushed first; -1: stop and end the round "no-target"). Phase kMoving, kStopping or kServing.
  virtual void redirect(int target, SimNanos now) = 0;
  // Consensus, between rounds: begin a new round now (trigger "consensus"), as a BEGIN would.
  virtual void rejoin(SimNanos now) = 0;
  // The record of the last round that ended (null: none yet), for a view that goes on changing.
  virtual DecisionRecord* last_decision() = 0;
  virtual void task_served(net::Cell cell) = 0;  // routes: a task held (autonomous: DONE)

 protected:
  ~RobotContext() = default;
};

class DecisionStrategy {
 public:
  virtual ~DecisionStrategy() = default;
  // Runs synchronous rounds of robot-to-robot exchange (DecisionRecord::distributed).
  virtual bool distributed() const { return false; }
  // Waits, before its first message, until the whole team is known (expected_robots, or the
  // answer timeout). False: starts with the robots it knows (a consensus that copes).
  virtual bool waits_for_team() const { return true; }
  // A round begins (BEGIN, pulled in, or autonomous); the previous one has ended.
  virtual void round_began(RobotContext& r) { (void)r; }
  // Own LOC, map and targets are known and every location is in: send own PREF to every robot
  // not excluded and enter kWaitPrefs. Default: send_distance_prefs().
  virtual void send_prefs(RobotContext& r, SimNanos now);
  // A PREF as a row of m values by target, or nullopt if it does not fit. Default:
  // row_by_target (each of t0..t<m-1> exactly once).
  virtual std::optional<std::vector<double>> pref_row(const std::vector<net::PrefEntry>& pref,
                                                      int m) const;
  // Every robot not excluded has a fitting PREF: decide (drive_to, end_round or kRounds).
  virtual void decide(RobotContext& r, SimNanos now) = 0;
  // Phase kRounds, after each message and at each tick: go on as far as it can.
  virtual void advance(RobotContext& r, SimNanos now) { (void)r, (void)now; }
  // A robot's message the core does not act on itself (XPREF, BID, extension types); called
  // in and out of rounds. True: the strategy consumed it.
  virtual bool on_message(RobotContext& r, const net::Message& m, SimNanos now) {
    (void)r, (void)m, (void)now;
    return false;
  }
  // The robot arrived on the round's target. True: the strategy goes on (the next task of a
  // route: it set phase kServing); false: the round ends "arrived".
  virtual bool on_arrival(RobotContext& r, SimNanos now) {
    (void)r, (void)now;
    return false;
  }
  // Phase kServing, at each tick.
  virtual void serve(RobotContext& r, SimNanos now) { (void)r, (void)now; }
  // The round has ended (its record is kept); the strategy may keep what late queries need.
  virtual void round_ended(RobotContext& r) { (void)r; }
  // Every tick the robot is woken for, in and out of rounds, before the round advances.
  virtual void tick(RobotContext& r, SimNanos now) { (void)r, (void)now; }
  // The first sim time tick() has work (kNoTickNeeded: none): the robot is woken then.
  virtual SimNanos wake_at() const { return INT64_MAX; }
};

// The thesis's PREF (DetermineOwnInitialPrefs): own costs plus a tie-break below 0.01, sorted
// ascending, keys t<j>, as it comes back through the codec; sent to every robot not excluded.
// Sets the round's own_row and the robot's own PREF; enters kWaitPrefs.
void send_distance_prefs(RobotContext& r, SimNanos now);
// The matrix in canonical order: rows are the robots of the round (self and every peer not
// excluded) in ascending address order, each its PREF row as on the wire. Sets the round's
// rows, rec.robots, rec.self_row, rec.costs and rec.heard_s (when each row's robot was last
// heard, `now` for its own).
alloc::CostMatrix canonical_matrix(RobotContext& r, SimNanos now);
// The decision is made and rec.own_target set (-1: none): stamp the decision time, then drive
// to the target, or end the round "no-target" saying `why_none`.
void act_on_decision(RobotContext& r, const std::string& why_none, SimNanos now);
// PREF / XPREF entries as a row by target index if they name each of 0..m-1 exactly once.
std::optional<std::vector<double>> row_by_target(const std::vector<net::PrefEntry>& e, int m);
// The body as it comes back through the codec (what every receiver sees); throws
// std::runtime_error if it does not parse back (a caller bug: the round ends "failed").
net::Body wire_round_trip(const std::string& self, const net::Body& body,
                          const net::FormatOptions& format);

}  // namespace garcia::agents
