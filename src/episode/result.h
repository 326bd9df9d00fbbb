// What one episode produced, as plain data: written to result.json by result_json.h (schema:
// schemas/result.json). Distances in metres, times in seconds; "sim" times are simulated,
// "wall" times are the wall clock (the only fields that differ between identical lockstep runs).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "episode/scenario.h"

namespace garcia::episode {

// How an episode ended; the exit status of `arena run` follows it.
enum class Outcome {
  kCompleted,    // every robot idle after the decision (exit 0)
  kTimeLimit,    // the time limit passed first (exit 3)
  kNoAgreement,  // every robot finished but they derived different assignments (exit 4)
  kFailed,       // the episode could not run (exit 5)
  kNoDecision,   // a robot's decision round failed (an allocator, plugin or planner threw) or
                 // did not converge (Appendix C's coupled selection at its iteration limit) (6)
  kNotReached,   // every robot decided and stopped, but one with a target did not reach it (7)
};
// "completed", "time_limit", "no_agreement", "failed", "no_decision", "not_reached"
const char* to_string(Outcome o);
int exit_code(Outcome o);  // 0, 3, 4, 5, 6, 7 (a bad scenario or option exits 1)

struct PoseOut {
  double x = 0;    // metres East
  double y = 0;    // metres North
  double yaw = 0;  // radians CCW from East
};

// One finished Garcia behaviour of a robot.
struct BehaviourOut {
  std::string kind;       // "move", "pivot", "wheels"
  double param = 0;       // metres or radians or seconds
  std::string status;     // "NORMAL", "STALL", "FALL_LEFT", ...
  double started_s = -1;  // sim time it began (-1: never ran)
  double ended_s = 0;     // sim time it ended
};

struct RobotOut {
  int index = 0;                               // robot index in the scenario
  std::string address;                         // its IPv4 address
  Cell start;                                  // start cell
  std::string facing;                          // start heading
  std::optional<int> target;                   // target index it decided for itself (null: none)
  std::optional<Cell> target_cell;             // that target's cell
  std::vector<std::optional<int>> view;        // the whole assignment as this robot derived it
  PoseOut final_pose;                          // ground truth at the end
  PoseOut final_odometry;                      // its own dead-reckoned pose at the end
  std::optional<double> distance_to_target_m;  // final ground truth to the target cell centre
  double path_length_m = 0;                    // ground-truth path length driven
  std::optional<double> arrival_s;             // sim time it became idle, only if it reached
  std::optional<bool> reached;                 // within reach_radius_m of the target (null: none)
  std::optional<std::string> stopped_by;       // status of the last behaviour that ran, or null
  std::optional<double> min_robot_distance_m;  // closest to another robot (null: it was alone)
  int stops = 0;                               // behaviours that ran and ended other than NORMAL
  int replans = 0;                             // paths planned again after sensor stops
  std::vector<BehaviourOut> behaviours;        // every behaviour it ran, in order
  std::string decision_outcome;                // its last round: "arrived", "failed", ...
  std::string decision_detail;                 // why, for a round that did not arrive
  bool pulled_in = false;                      // it missed BEGIN; a peer's query started it
};

struct DecisionOut {
  int iterations = 0;      // allocator iterations or rounds (max over robots)
  double sim_time_s = 0;   // BEGIN to the last robot's decision, simulated
  double wall_time_s = 0;  // the same span on the wall clock
  // What loss cost the decision: repeats sent to recover lost messages, per phase.
  int host_resends = 0;   // setup: the host's repeats of MAP/LOC/TAR/BEGIN
  int where_repeats = 0;  // locations: WHERE queries after the first (all robots)
  int what_repeats = 0;   // preferences: WHAT queries after the first (all robots)
  int pulled_in = 0;      // robots that lost BEGIN and were started by a peer's query
};

// Control auth at the receivers (net/auth.h), in a keyed run only.
struct AuthOut {
  std::string mode;                                 // sign or require (off: no auth block)
  std::uint64_t refused = 0;                        // messages the verifiers refused
  std::map<std::string, std::uint64_t> refused_by;  // by code: untagged, bad_tag, replayed, ...
  std::uint64_t untagged = 0;                       // accepted without a tag (sign)
};

struct MessagesOut {
  std::uint64_t total = 0;                            // messages sent (all endpoints)
  std::map<std::string, std::uint64_t> by_type;       // "PREF" -> count, ...
  std::map<std::string, std::uint64_t> by_transport;  // "udp", "tcp" -> count
  std::uint64_t bytes = 0;                            // payload bytes sent
  std::uint64_t dropped = 0;                          // dropped by fault injection
  std::uint64_t rejected = 0;                         // malformed input rejected by receivers
  std::optional<AuthOut> auth;                        // keyed runs: what the verifiers did
};

struct CollisionOut {
  double time_s = 0;  // sim time contact began
  std::string a;      // robot ("r0"; the lower index of two robots)
  std::string b;      // the other robot ("r1") or the geom it hit ("wall_north")
};

struct FallOut {
  double time_s = 0;  // sim time the fall was detected
  std::string robot;  // "r0"
};

struct CostOut {
  double chosen_m = 0;   // summed start-to-target distance of the assignment as run
  double optimal_m = 0;  // the optimal assignment on the same matrix
  double gap_m = 0;      // chosen - optimal
  double gap_ratio = 0;  // gap / optimal (0 when optimal is 0)
};

// A mission's per-target record (docs/missions.md): times in simulated seconds.
struct MissionTargetOut {
  int index = 0;                           // scenario target index
  double appear_s = 0;                     // when it became known
  std::optional<double> first_assigned_s;  // first decision that gave it to a robot (null: none)
  int reassigned = 0;                      // later rounds that gave it to a robot again
  std::optional<double> served_s;          // service complete (null: never)
  std::optional<int> served_by;            // robot index that served it
};

// A behaviour of a mission's drive that ran and ended other than NORMAL (a STALL, a ranger...).
struct MissionStopOut {
  int task = -1;       // the scenario target the drive was for
  std::string status;  // "STALL", "FRONT_LEFT", ...
  double ended_s = 0;  // sim time it ended
};

// A mission's per-robot record.
struct MissionRobotOut {
  int index = 0;                      // robot index
  std::vector<int> tasks;             // target indices it was sent to, in order (one per decision)
  double distance_m = 0;              // ground-truth path length
  double wasted_m = 0;                // of it, driven toward targets it did not serve on that drive
  double idle_s = 0;                  // time neither driving toward a target nor failed
  std::optional<double> failed_s;     // sim time it failed (null: never)
  std::vector<MissionStopOut> stops;  // every drive's stopped behaviours, in order
};

// The mission section: one round for a one-shot run.
// A plan against the exhaustive optimum of one objective (route-cost units: the PREF's).
struct RouteGapOut {
  double cost = 0;       // the plan's
  double optimum = 0;    // the best plan's
  double gap = 0;        // cost - optimum
  double gap_ratio = 0;  // gap / optimum (0 when the optimum is 0)
};
// The first round's routes against the optimum (small static missions, mission_optimum.h).
struct MissionOptimumOut {
  RouteGapOut sum;       // sum of route lengths
  RouteGapOut makespan;  // the longest route
};

struct MissionOut {
  std::vector<MissionTargetOut> targets;      // by target index
  std::vector<MissionRobotOut> robots;        // by robot index
  std::optional<double> makespan_s;           // last service time (null: nothing served)
  std::optional<double> latency_mean_s;       // appear -> served, over served targets
  std::optional<double> latency_max_s;        // the longest of them
  std::optional<double> wait_mean_s;          // appear -> first assignment, over assigned ones
  int rounds = 0;                             // decision rounds the team ran
  int interruptions = 0;                      // rounds that flushed robots mid-motion
  std::optional<double> messages_per_served;  // messages.total / served targets
  std::optional<MissionOptimumOut> optimum;   // small static missions only (else not written)
};

// How the physics stepped a tiled run (physics/tile_set.h); tiles = 1: one model.
struct PhysicsOut {
  int tiles = 1;                // tiles the arena was cut into
  std::string layout;           // e.g. "2 x 2 tiles of 4 x 4 m" (tiled only)
  std::uint64_t handovers = 0;  // robots handed from tile to tile
  int regrown = 0;              // tiles recompiled larger for robots driving in
};

// One robot under a radio that is not perfect: what it knew when it decided.
struct RadioRobotOut {
  int index = 0;                           // robot index
  std::vector<std::string> team;           // robots of its last decision (its view of the team)
  int decisions = 0;                       // decisions the staleness figures are over
  std::optional<double> staleness_mean_s;  // age of the newest message from each teammate at
  std::optional<double> staleness_max_s;   //   each decision: mean and max (null: no teammate)
  std::vector<std::vector<int>> hops;      // relays on: per decision, per row of its team, the
                                           //   radio hops that robot's PREF travelled (0: own)
};

// The radio's effect on the run (written only when the radio is not perfect, docs/radio.md).
struct RadioOut {
  std::string model;                          // radio.model as written
  std::map<std::string, std::uint64_t> lost;  // out_of_range, blocked_by_wall, faded,
                                              // over_capacity: messages the radio lost
  std::uint64_t lost_total = 0;               // their sum
  int full_views = 0;                         // robots whose last decision had every robot
  std::vector<RadioRobotOut> robots;          // per robot
  std::optional<double> staleness_mean_s;     // over every robot's decisions and teammates
  std::optional<double> staleness_max_s;      // the oldest of them
  bool vfc = false;                           // robots relayed through fusion centres
  int hops_max = 0;                           // relays on: the most hops any PREF travelled
};

struct EpisodeResult {
  Scenario scenario;                   // as run (after command-line overrides)
  Outcome outcome = Outcome::kFailed;  // how it ended
  std::string reason;  // why it did not complete, or what went wrong in a completed one
  std::vector<std::optional<int>> assignment;  // per robot: target index or null (robot 0's view)
  bool decided = false;                        // every robot derived an assignment (else
                                               // agreement, valid: false here, null in JSON)
  bool agreement = false;                      // every robot derived the same assignment
  bool valid = false;                          // no target is held by two robots
  int reached = 0;                             // robots that reached their target
  int with_target = 0;                         // robots that had a target to reach
  std::vector<RobotOut> robots;                // per robot
  DecisionOut decision;                        // decision timing
  MessagesOut messages;                        // traffic counters
  std::vector<CollisionOut> collisions;        // robot-robot and robot-wall contacts
  std::vector<FallOut> falls;                  // ledge falls
  CostOut cost;                                // assignment quality
  double sim_time_s = 0;                       // simulated length of the episode
  double wall_time_s = 0;                      // wall-clock length
  double rtf = 0;                              // sim_time_s / wall_time_s
  std::uint64_t watchdog_fires = 0;            // lockstep ticks forced by the gate watchdog
  MissionOut mission;                          // tasks over time (docs/missions.md)
  PhysicsOut physics;                          // tiles (written to result.json when tiled)
  std::optional<RadioOut> radio;               // a radio that is not perfect (else not written)
};

}  // namespace garcia::episode
