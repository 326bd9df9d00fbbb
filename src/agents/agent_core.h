// The decision logic of one robot (the thesis's AppServer, docs/protocol.md, "The decision round as
// this project runs it"), as a state machine without sockets or threads: fed typed messages and
// clock ticks, it queues messages in an outbox and drives its body through RobotHardware.
// RobotAgent runs it on a thread over a net Endpoint; tests feed it directly.
//
// Round: BEGIN -> wait for own LOC, map and targets -> WHERE (every query_interval_s) of robots
// whose location is unknown -> own PREF (distances + tie-break, sorted ascending as Appendix H)
// to every known robot -> WHAT (every query_interval_s) of robots whose PREF is missing ->
// matrix -> allocator (centralized: solve; distributed: XPREF/BID rounds) -> planner ->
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
#include "alloc/registry.h"
#include "agents/participant.h"
#include "plan/planner.h"
#include "core/rng.h"
#include "core/sim_time.h"
#include "physics/robot_hardware.h"

namespace garcia::agents {

// Where the decision round is.
enum class AgentPhase {
  kIdle,           // waiting for BEGIN (answers queries, beacons)
  kWaitSetup,      // BEGIN seen; waiting for own LOC, a map and targets
  kWaitLocations,  // asking WHERE of robots whose location is unknown
  kWaitPrefs,      // own PREF sent; asking WHAT of robots whose PREF is missing
  kRounds,         // distributed allocator: exchanging XPREF / BID / per-iteration PREF rounds
  kMoving,         // behaviours queued; waiting for the body to be idle
  kStopping,       // STOP flushed the behaviours; waiting for the body to be idle
  kServing,        // on a task of its route: holding the cell for its service time, then on
  kQuit,           // QUIT: the agent is finished
};
const char* phase_name(AgentPhase p);  // "idle", "wait-setup", ...

class AgentCore final : public Participant {
 public:
  // `registry` and `body` must outlive the core. Throws std::invalid_argument on a bad config
  // (no address, unknown allocator or planner, beacon bounds out of order).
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

  AgentPhase phase() const { return phase_; }                             // where the round is
  bool finished() const override { return phase_ == AgentPhase::kQuit; }  // QUIT seen
  const AgentResult& result() const { return result_; }                   // what it did so far
  const AgentConfig& config() const { return config_; }                   // as constructed
  int map_rows() const { return map_rows_; }            // from the last MAP (0: none yet)
  int map_cols() const { return map_cols_; }            // from the last MAP (0: none yet)
  std::optional<net::ControlLoc> own_location() const;  // LOC if known
  std::vector<std::string> known_robots() const;        // addresses heard of, ascending

 private:
  struct Peer;   // what it knows of another robot
  struct Round;  // the state of the current decision
  void learn(const std::string& address, SimNanos now);
  void handle_control(const net::Message& m, SimNanos now);
  void begin_round(SimNanos now, bool pulled_in);  // BEGIN, or a peer's round reached us first
  bool is_repeated_begin(SimNanos now) const;      // a re-sent BEGIN of the round just run
  void handle_robot(const net::Message& m, SimNanos now);
  void send_tcp(const std::string& to, net::Body body);
  void send_udp(net::Body body);
  void beacon(SimNanos now);
  void apply_host_location(const net::ControlLoc& loc);
  void advance(SimNanos now);  // runs the phase machine as far as it can go
  bool setup_ready() const;
  bool silent(const Peer& peer, SimNanos now) const;  // unheard for drop_silent_s (if > 0)
  void enter_locations(SimNanos now);
  void enter_prefs(SimNanos now);
  std::vector<double> own_target_costs() const;  // PREF values by config_.costs (pref_costs.h)
  bool prefs_complete(SimNanos now);
  void decide(SimNanos now);
  // Routes (agent_routes.cc): the task-to-task costs by the PREF's cost rule, the route
  // allocator, the first task; then each arrival holds the task and drives on to the next.
  void decide_routes(const alloc::CostMatrix& costs, SimNanos now);
  alloc::CostMatrix task_costs() const;  // m x m travel between the round's targets
  bool next_leg(SimNanos now);           // arrived: record the leg, hold, next (false: none)
  void serve_on(SimNanos now);           // kServing: drive to the next task once held
  void publish_round_vector(int round, const std::vector<double>& v, const std::string& to);
  std::vector<double> wire_round_trip(int round, const std::vector<double>& v) const;
  void on_round_vector(const std::string& from, int round, std::vector<double> v);
  void try_advance_rounds(SimNanos now);
  // Appendix C's exchange (WireFormat::kThesisPref, agent_thesis_rounds.cc).
  // A peer's PREF as a row of m values (by key, or by position for kThesisPref), null if it
  // has none that fits; computed once per PREF (Peer caches it).
  const std::vector<double>* peer_row(const Peer& peer, int m) const;
  std::optional<std::vector<double>> thesis_row(const std::vector<net::PrefEntry>& pref,
                                                int m) const;  // peer_row's rule, uncached
  void enter_thesis_prefs(SimNanos now);  // initial PREF 1 - d/d_max, in target order
  void decide_thesis(SimNanos now);       // rows: others as learnt, self last
  void try_thesis_iteration(SimNanos now);
  void finish_distributed(const alloc::Step& step, SimNanos now);  // record, move or end
  // Motion (agent_motion.cc): plan, queue, react to what the sensors report, conclude.
  void start_motion(int target, SimNanos now);
  plan::Plan plan_own(int target);         // this robot's plan from the round's start
  // Before the first plan: steps onto the centre of its cell (and, for a plan that assumes
  // the LOC's compass facing, onto that facing) when odometry puts it off (a STOP, a push).
  std::vector<plan::MotionStep> onto_own_cell();
  void finish_motion(SimNanos now);  // collect results; step on; conclude when idle
  bool step_on(SimNanos now);        // stepwise: next step / reaction; true = motion over
  void run_step(SimNanos now);       // queue the next step of the motion queue
  void arm_rangers();                // front thresholds for the running step, this tick
  void react(const BehaviorResult& b, SimNanos now);
  // The front ranger that ended a move (`status`) sees a cell the map already blocks, or off it.
  bool saw_known_obstacle(BehaviorStatus status, const Pose2& o,
                          const maps::GridSpec& grid) const;  // a plan step ended other than NORMAL
  void replan(SimNanos now);  // plan again from odometry around avoided cells
  // Parking off a passage (agent_parking.cc): sets the waiting cell before the first plan.
  void choose_parking(int target, SimNanos now);
  bool hold_step(SimNanos now);     // at the waiting cell: wait more (true) or drive on (false)
  bool count_replan(SimNanos now);  // false: the limit is reached (outcome set)
  void conclude(SimNanos now);      // LOC from odometry, outcome, back to idle
  void end_round(const std::string& outcome, const std::string& detail, SimNanos now);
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
  bool distributed_ = false;                            // the allocator runs synchronous rounds
  alloc::WireFormat wire_ = alloc::WireFormat::kXPref;  // how its vectors travel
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
  std::unique_ptr<Round> last_round_;  // the previous one: answers late round queries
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
