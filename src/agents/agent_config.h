// Configuration of one robot agent (the thesis's AppServer) and what its decision logic hands
// to the transport. Plain structs with defaults; the episode layer fills them from a scenario.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "alloc/allocator.h"
#include "maps/occupancy.h"
#include "net/codec.h"
#include "net/message.h"
#include "net/transport.h"
#include "maps/grid.h"

namespace garcia::agents {

// How a robot reacts to what its sensors report while it moves (docs/motion.md). Used by
// planners that read the map (Planner::uses_map()); thesis-grid and direct run their plan open
// loop, as the thesis's robots did.
// A front ranger may end a move only for an object nearer (from the sensor face) than the
// move's remaining distance plus this: at a cell centre facing a wall on that cell's edge the
// front rangers read 0.167 m (0.5 m cells), so a move ending there is not cut short, while an
// object inside the end cell (nearer than 0.12 m at the end) still stops it (docs/motion.md).
inline constexpr double kRangerArmClearanceM = 0.12;

struct MotionReaction {
  // Front rangers end a forward move below this reading (0: off). 0.30 m: above the 0.167 m
  // they read at a cell centre facing a wall on the next cell's near edge (seen before the
  // move starts), below the 0.41 m of a wall along the side of the cell (angled 30 degrees
  // outward, they see it; it must not stop a move). See docs/motion.md, "Reactions".
  double front_threshold_m = 0.30;
  double backoff_min_s = 0.5;   // seeded, simulated-time wait after a stop: lower bound
  double backoff_max_s = 2.0;   // upper bound
  double blocked_for_s = 20.0;  // a cell seen occupied is avoided for this long
  int max_replans = 8;          // replans per target before the attempt ends "gave-up"
  double hold_max_s = 90.0;     // parking off a passage: longest wait before driving on
};

// A task's service time (a mission target's service_s): a robot driving a route of several
// tasks holds the task's cell this long before driving on to the next.
struct TaskService {
  net::Cell cell;        // the task's cell
  double service_s = 0;  // simulated seconds to hold it
};

// How the robot's rounds follow each other (a scenario's mission.replan, docs/missions.md).
enum class MissionPolicy {
  kSingle,  // one decision per BEGIN, one target per robot (the thesis)
  // A mission that replans on the host's BEGIN: a centralized allocator gives each robot a
  // route (make_routes; one-target allocators give a route of one task) and the robot drives
  // it task by task, holding each task's cell for its service time.
  kRoutes,
  // As kRoutes, and after its first round the robot tells the others which targets it served
  // (Q DONE) and that it is idle (Q IDLE); the team starts the next round itself, without
  // BEGIN, once every robot that is not silent has said IDLE.
  kAutonomous,
};

struct AgentConfig {
  std::string address;  // own IPv4 (field 1 of every message it sends), required
  std::string name;     // body name for logs and the result, e.g. "r0"
  maps::GridSpec grid;        // arena geometry (square, origin); MAP replaces rows/cols
  std::string allocator = "column-decided";       // registry name (alloc/registry.h)
  alloc::Params allocator_params;                 // --param key=value pairs for it
  std::string planner = "thesis-grid";            // registry name (plan/planner.h)
  std::shared_ptr<const maps::OccupancyMap> occupancy;  // the onboard map (null: every cell free)
  std::string costs = "euclidean";  // PREF values: "euclidean" (thesis) or "path" (planner)
  MotionReaction reaction;          // sensor reactions of map-aware planners
  double beacon_min_s = 5.0;        // shortest sim time between beacons (listing: 5 s)
  double beacon_max_s = 20.0;       // longest (listing: 5 + rand()%15 < 20 s)
  double query_interval_s = 1.0;    // ask WHERE / WHAT again after this long (listing: 1 s)
  double answer_timeout_s = 30.0;   // sim s after which a silent robot is left out of a round
  // > 0: a robot unheard for this long (sim s) is left out of a round at once and does not count
  // toward expected_robots (a mission's silence timeout; a failed robot leaves the team). 0: off.
  double drop_silent_s = 0;
  int expected_robots = 0;  // team size (self included) to wait for; 0: whoever is known
  bool tiebreak = true;     // add the thesis's random amount below 0.01 to each distance
  // A BEGIN within this many sim seconds of the last one acted on, with MAP, LOC and TAR as
  // they were then and that round run to its end, is a re-send of it (a host repeating its
  // setup under loss): ignored. After STOP or a failed round a BEGIN always decides again.
  double repeat_begin_window_s = 30.0;
  net::FormatOptions format;  // how its messages are written (the endpoint uses the same)
  MissionPolicy mission = MissionPolicy::kSingle;  // how rounds follow each other
  std::vector<TaskService> task_service;            // hold times of the tasks (none listed: 0 s)
  bool vfc = false;  // relay beacons and vectors through fusion centres (agents/vfc_relay.h)

  // A centralized allocator gives each robot a route (replanning missions).
  bool routes() const { return mission != MissionPolicy::kSingle; }
  // The team starts its rounds itself (DONE / IDLE).
  bool autonomous() const { return mission == MissionPolicy::kAutonomous; }
};

// A message the agent wants sent: broadcast by UDP, or by TCP to one robot (`to`).
struct Outgoing {
  net::Transport via = net::Transport::kTcp;  // transport
  std::string to;                             // TCP: destination address; UDP: empty (broadcast)
  net::Message message;                       // what to send (sender = own address)
};

}  // namespace garcia::agents
