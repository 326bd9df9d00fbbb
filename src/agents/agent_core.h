// The decision logic of one robot (the thesis's AppServer, docs/protocol.md, "The decision round as
// this project runs it"), as a state machine without sockets or threads: fed typed messages and
// clock ticks, it queues messages in an outbox and drives its body through RobotHardware.
// RobotAgent runs it on a thread over a net Endpoint; tests feed it directly.
//
// Round: BEGIN -> wait for own LOC, map and targets -> WHERE (every query_interval_s) of robots
// whose location is unknown -> own PREF (distances + tie-break, sorted ascending as Appendix H)
// to every known robot -> WHAT (every query_interval_s) of robots whose PREF is missing ->
// the decision, by the robot's DecisionStrategy (agents/strategy_registry.h: centralized solve,
// routes, XPREF/BID rounds, Appendix C iterations, or an algorithm of its own) -> planner ->
// behaviours -> idle -> LOC from odometry, BEACON -> wait for the next BEGIN.
//
// Agreement: the matrix rows are the robots in ascending address order (self included) and
// every value is the one on the wire, own PREF included (formatted and parsed back), so robots
// that hold the same PREF messages build the same matrix and derive the same assignment. The
// thesis puts itself last and the others in the order it heard them, so two robots' matrices
// are permutations of each other and an order-sensitive allocator (column-decided resolves
// ties by row order) could disagree; a fixed order removes that. A robot that sends nothing
// for answer_timeout_s is left out (DecisionRecord::excluded).
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agents/agent_config.h"
#include "agents/agent_result.h"
#include "agents/decision_strategy.h"
#include "agents/motion_controller.h"
#include "agents/participant.h"
#include "agents/round_state.h"
#include "agents/vfc_relay.h"
#include "alloc/registry.h"
#include "core/rng.h"
#include "core/sim_time.h"
#include "physics/robot_hardware.h"
#include "plan/planner.h"

namespace garcia::agents {

class AgentCore final : public Participant, private RobotContext {
 public:
  // `registry` and `body` must outlive the core. Throws std::invalid_argument on a bad config
  // (no address, unknown allocator or planner, beacon bounds out of order). The decision
  // strategy comes from StrategyRegistry::global().
  AgentCore(AgentConfig config, const alloc::AllocatorRegistry& registry, RobotHardware& body,
            Rng rng);
  // Same, with `planner` instead of the built-in named by config.planner (tests, plugins).
  AgentCore(AgentConfig config, const alloc::AllocatorRegistry& registry, RobotHardware& body,
            Rng rng, std::unique_ptr<plan::Planner> planner);
  ~AgentCore() override;

  void start(SimNanos now) override;  // first beacon, timers from `now`
  void on_message(const net::Message& m, net::Transport via, SimNanos now) override;  // one
  void on_tick(SimNanos now) override;               // timers, body completion
  std::vector<Outgoing> take_outbox() override;      // messages queued since the last call
  net::ParseContext parse_context() const override;  // limits from the last MAP
  // Idle: the next beacon. Driving open loop: the next beacon, or when the body reports.
  // Anything else (a round collecting answers, stepwise motion, serving): every tick.
  TickNeed tick_need() const override;
  // An allocator, plugin or planner threw: the round (if any) ends "failed" with `what`, the
  // body's queue is flushed, and the robot waits for the next BEGIN.
  void on_failure(const std::string& what, SimNanos now) noexcept override;

  // Power lost (a scenario's fail event): the body's queue is flushed (it stops), a round in
  // progress ends "failed", and until power_on the robot sends nothing and ignores every
  // message and timer, as a switched-off robot.
  void power_off(SimNanos now);
  // Power back (recover): LOC from its odometry (where it stopped), a beacon at once, and it
  // answers and joins rounds again.
  void power_on(SimNanos now);
  bool powered() const { return powered_; }  // false between power_off and power_on

  AgentPhase phase() const override { return phase_; }                    // where the round is
  bool finished() const override { return phase_ == AgentPhase::kQuit; }  // QUIT seen
  const AgentResult& result() const { return result_; }                   // what it did so far
  const AgentConfig& config() const override { return config_; }          // as constructed
  int map_rows() const { return map_rows_; }            // from the last MAP (0: none yet)
  int map_cols() const { return map_cols_; }            // from the last MAP (0: none yet)
  std::optional<net::ControlLoc> own_location() const;  // LOC if known
  std::vector<std::string> known_robots() const;        // addresses heard of, ascending

 private:
  // RobotContext: what the decision strategy may use (agents/decision_strategy.h).
  const alloc::AllocatorRegistry& registry() const override { return registry_; }
  std::map<std::string, Peer>& peers() override { return peers_; }
  bool in_round() const override { return round_ != nullptr; }
  Round& round() override { return *round_; }
  void set_phase(AgentPhase p) override { phase_ = p; }
  void send(const std::string& to, net::Body body) override { send_tcp(to, std::move(body)); }
  void broadcast(net::Body body) override { send_udp(std::move(body)); }
  void set_own_pref(net::QueryPref pref) override { own_pref_ = std::move(pref); }
  // A peer's PREF as a row of m values by the strategy's rule, null if it has none that
  // fits; computed once per PREF (Peer caches it).
  const std::vector<double>* peer_row(const Peer& peer, int m) const override;
  std::vector<double> own_target_costs() const override;  // PREF values (pref_costs.h)
  Rng& tiebreak_rng() override { return tiebreak_rng_; }
  const plan::Planner& planner() const override { return *planner_; }
  std::optional<net::ControlLoc> location() const override { return loc_; }
  void drive_to(int target, SimNanos now) override { start_motion(target, now); }
  void end_round(const std::string& outcome, const std::string& detail, SimNanos now) override;
  void record_leg(const DecisionRecord& rec) override { result_.decisions.push_back(rec); }
  void reset_motion() override;
  void redirect(int target, SimNanos now) override;  // agent_motion.cc
  void rejoin(SimNanos now) override { begin_round(now, true, "consensus"); }
  DecisionRecord* last_decision() override {
    return result_.decisions.empty() ? nullptr : &result_.decisions.back();
  }
  void task_served(net::Cell cell) override;  // autonomous: DONE to every robot

  void learn(const std::string& address, SimNanos now);
  void handle_control(const net::Message& m, SimNanos now);
  // BEGIN, or a peer's round reached us first (pulled in), or the strategy's own (`trigger`).
  void begin_round(SimNanos now, bool pulled_in, const char* trigger = nullptr);
  bool is_repeated_begin(SimNanos now) const;      // a re-sent BEGIN of the round just run
  void handle_robot(const net::Message& m, SimNanos now);
  // Fusion centres (agent_relay.cc): a RELAY's original, taken in as if heard from its sender;
  // what a direct or relayed message passes on; the VFC announcement when due.
  void handle_relay(const net::Message& m, const net::QueryRelay& relay, SimNanos now);
  void pass_on(const net::Message& m, int hops, const std::string& via, SimNanos now);
  void announce_vfc(SimNanos now, bool always);
  void send_tcp(const std::string& to, net::Body body);
  void send_udp(net::Body body);
  void beacon(SimNanos now);
  void apply_host_location(const net::ControlLoc& loc);
  void advance(SimNanos now);  // runs the phase machine as far as it can go
  bool setup_ready() const;
  bool silent(const Peer& peer, SimNanos now) const;  // unheard for drop_silent_s (if > 0)
  void enter_locations(SimNanos now);
  void advance_locations(SimNanos now);  // kWaitLocations: WHERE until every LOC is in
  void advance_prefs(SimNanos now);      // kWaitPrefs: WHAT until every PREF is in
  bool prefs_complete(SimNanos now);
  // Motion (agent_motion.cc): the controller drives; the round concludes when it is over.
  void start_motion(int target, SimNanos now);  // plan and queue (phase kMoving)
  void finish_motion(SimNanos now);             // results in, next step; conclude when over
  void conclude(SimNanos now);                  // LOC from odometry, outcome, back to idle
  void stop(SimNanos now);

  // Autonomous missions (agent_autonomous.cc): DONE and IDLE, and rounds the team starts itself.
  void autonomous_tick(SimNanos now);  // after a round: hold, DONE, IDLE; next round
  bool autonomous_message(const net::Message& m, SimNanos now);  // DONE/IDLE (true: handled)
  void autonomous_round_began();                                 // every peer must say IDLE again
  void autonomous_round_ended(SimNanos now);     // hold an arrived task, then DONE and IDLE
  void autonomous_power(bool on, SimNanos now);  // off: nothing pending; on: IDLE at once
  void autonomous_beacon();                      // IDLE again with each beacon while idle
  bool team_idle(SimNanos now) const;            // every peer not silent has said IDLE
  void announce_done(net::Cell cell);            // DONE to every known robot; drop the cell
  double service_of(net::Cell cell) const;       // the task's service_s (0: none listed)

  AgentConfig config_;
  const alloc::AllocatorRegistry& registry_;
  RobotHardware& body_;
  std::unique_ptr<plan::Planner> planner_;
  std::unique_ptr<DecisionStrategy> strategy_;  // how the team decides (its own state)
  std::unique_ptr<MotionController> motion_;    // how it drives to its target
  AgentPhase phase_ = AgentPhase::kIdle;
  std::vector<Outgoing> outbox_;
  std::map<std::string, Peer> peers_;  // by address
  int learned_ = 0;                    // robots learnt so far (Peer::order)
  // What the host told this robot.
  int map_rows_ = 0, map_cols_ = 0;
  std::vector<net::Cell> targets_;
  std::optional<net::ControlLoc> loc_;
  std::optional<net::ControlLoc> pending_loc_;  // LOC that came while moving: applied after
  std::optional<net::ControlLoc> host_loc_;     // the last LOC the host sent (re-sends ignored)
  struct Setup {                                // what a round decided on: MAP, TAR, host LOC
    int rows = 0, cols = 0;
    std::vector<net::Cell> targets;
    std::optional<net::ControlLoc> loc;
    bool operator==(const Setup&) const = default;
  };
  std::optional<Setup> last_setup_;          // taken when the last round read its setup
  SimNanos last_begin_ = -1;                 // when the last round began (-1: never)
  Setup current_setup() const;               // as the host's messages left it now
  std::optional<net::QueryPref> own_pref_;   // the PREF it answers WHAT with (this round)
  std::optional<net::QueryPref> last_pref_;  // the last round's: answers a late WHAT when idle
  SimNanos next_beacon_ = 0;
  std::unique_ptr<Round> round_;       // the current decision, if any
  std::optional<int> redirect_;        // redirect(): the target to drive to once stopped
  std::unique_ptr<VfcRelay> relay_;    // fusion-centre relays (config.vfc), else null
  int inbound_hops_ = 1;               // radio hops of the message being handled (1: direct)
  Rng beacon_rng_;                     // beacon intervals
  Rng tiebreak_rng_;                   // tie-break amounts
  Rng reaction_rng_;                   // backoff waits after a sensor stop
  int decisions_ = 0;                  // BEGINs acted on
  bool powered_ = true;                // false: switched off by a fail event
  AgentResult result_;

  struct Autonomy {                      // autonomous missions: between two rounds
    bool pending = false;                // a round ended; DONE / IDLE not sent yet
    SimNanos ready_at = 0;               // send them then (after holding an arrived task)
    std::optional<net::Cell> done_cell;  // the task to announce as served first
    SimNanos idle_sent = -1;             // when IDLE went out after the last round (-1: not yet)
    bool since_power_on = false;         // powered on and no round since: any round pulls it in
  } auto_;
};

}  // namespace garcia::agents
