// What one robot agent did, for result.json (the episode layer writes it). Plain data; every
// time is simulated seconds unless the name says wall. Rows of every matrix are in the
// canonical robot order (addresses ascending as numbers), which every robot uses.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "alloc/cost_matrix.h"
#include "net/message.h"
#include "physics/robot_hardware.h"

namespace garcia::agents {

// A robot left out of a decision, and why.
struct Exclusion {
  std::string address;  // who
  std::string reason;   // "no LOC answer", "no PREF answer", ...
};

// One decision round, from BEGIN to the end of the motion (or STOP).
struct DecisionRecord {
  int index = 0;                           // 0-based count of BEGINs acted on
  std::string outcome;                     // "arrived", "no-target", "stopped", "failed",
                                           // "gave-up", "ledge", "unreachable", ...
  std::string detail;                      // human-readable note on the outcome
  std::string allocator;                   // registry name used
  bool distributed = false;                // ran synchronous rounds over XPREF / BID
  std::vector<std::string> robots;         // matrix row order: robot addresses, self included
  int self_row = -1;                       // this robot's row
  std::vector<net::Cell> targets;          // the target list the decision used (copy)
  std::vector<std::vector<double>> costs;  // the matrix used: PREF values as on the wire
  std::vector<double> heard_s;             // per row: sim time of the newest message from that
                                           // robot when the matrix was built (own row: then)
  std::vector<int> hops;                   // fusion-centre relays on: per row, the radio hops its
                                           // PREF travelled (0 own, 1 heard directly); else empty
  std::vector<Exclusion> excluded;         // known robots left out (answer timeout)
  int expected_missing = 0;                // expected_robots not heard of when deciding
  alloc::Assignment assignment;            // per row: target index or -1 (this robot's view)
  int own_target = -1;                     // the target this robot went to, -1 none
  int rounds = 0;                          // synchronous rounds (distributed), else 0
  int iterations = 0;                      // the allocator's own count (alloc::Solution::
                                           // iterations); distributed: the rounds run
  long long messages = 0;                  // robot-to-robot messages the allocator counted
  bool converged = true;                   // false: stopped at an iteration limit
  double begin_s = -1;                     // BEGIN acted on
  bool pulled_in = false;                  // BEGIN was lost: a peer's WHAT/PREF started it
  // What started the round: "begin" (the host's BEGIN), "pulled-in" (a peer's round traffic),
  // "autonomous" (every robot of the team said IDLE; autonomous missions).
  std::string trigger = "begin";
  int where_repeats = 0;                   // WHERE queries sent after the first (loss)
  int what_repeats = 0;                    // WHAT queries sent after the first (loss)
  double prefs_sent_s = -1;                // own PREF computed and sent
  double decided_s = -1;                   // assignment known
  double motion_end_s = -1;                // robot idle again after its behaviours
  double decide_wall_ms = -1;              // wall time from BEGIN to the assignment
  double begin_wall_s = -1;    // BEGIN acted on, steady clock (s since its epoch; not written)
  double decided_wall_s = -1;  // assignment known, the same clock (-1: never)
  std::vector<BehaviorResult> behaviours;  // each queued behaviour and how it ended
  int replans = 0;                         // plans made again after a sensor stop (map-aware
                                           // planners, docs/motion.md "Reactions")
  net::Cell end_cell = kUnsetLocation;     // LOC set from odometry after moving (9999: lost)
  net::Dir end_dir = net::Dir::kUnknown;   // facing set from odometry after moving
  // Routes (a mission's time-extended allocator): one record per task driven, in order.
  std::vector<int> route;     // this robot's route from the decision (indices of targets)
  int leg = 0;                // position of own_target on that route (0: the first task)
  double drive_start_s = -1;  // when the drive to own_target began (-1: it never moved)
  std::vector<std::vector<int>> routes;         // every row's route (the decision's plan)
  std::vector<std::vector<double>> task_costs;  // the task-to-task matrix it was solved on
};

// Everything one agent reports at the end of a run.
struct AgentResult {
  std::string address;                      // own IPv4
  std::string name;                         // body name
  std::vector<DecisionRecord> decisions;    // in order
  net::Cell final_cell = kUnsetLocation;    // last own LOC (9999 = unknown)
  net::Dir final_dir = net::Dir::kUnknown;  // last own facing
  std::vector<std::string> known_robots;    // every robot heard of, ascending
  std::uint64_t beacons_sent = 0;           // UDP beacons
  std::uint64_t messages_handled = 0;       // messages acted on (own broadcasts excluded)
  bool quit = false;                        // ended by QUIT
  double quit_s = -1;                       // sim time of that QUIT (-1: none)
  std::string quit_from;                    // who sent it (field 1 of the CONTROL message)
};

}  // namespace garcia::agents
