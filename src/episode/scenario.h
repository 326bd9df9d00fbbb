// A scenario: everything one episode needs, as plain structs with in-class defaults. Read from
// JSON by scenario_json.h (schema: schemas/scenario.schema.json); the built-in default (the
// thesis's Figure 24 setup) is in default_scenario.h. Rows grow downward (South), columns grow
// right (East), as in the thesis's map.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/clock_mode.h"
#include "maps/grid.h"
#include "net/radio_model.h"

namespace garcia::episode {

using garcia::Cell;  // a map cell: row grows South, col grows East (maps/grid.h)

// One robot: where it starts and which way it faces (N, NE, E, SE, S, SW, W, NW).
struct RobotSpec {
  Cell cell;                 // start cell
  std::string facing = "N";  // start heading; the thesis's robots assume North
};

// Which allocator decides, with its free-form parameters (passed through to the allocator).
struct AllocatorSpec {
  std::string name = "column-decided";               // a name from `arena list`
  nlohmann::json params = nlohmann::json::object();  // allocator-specific, e.g. {"beta": 0.7}
  std::string plugin;  // shared library exporting it (docs/allocators.md); "" = built-in
  std::string costs = "euclidean";  // what robots rank targets by: euclidean (cell distance, as
                                    // the thesis) or path (the planner's path cost, metres)
};

struct ClockSpec {
  ClockMode mode = ClockMode::kLockstep;  // lockstep: as fast as the CPU; realtime: paced
  double rtf = 1.0;                       // realtime: simulated seconds per wall second (>0)
};

// How the World steps the scene (physics/tile_set.h): one MuJoCo model, or the arena cut into
// tiles stepped on a few threads, for teams too large for one model.
struct PhysicsSpec {
  std::string tiles = "1";  // "1" (one model), "auto" or "COLSxROWS"
  int threads = 1;          // threads stepping the tiles (results do not depend on it)
};

enum class HostKind { kBuiltIn, kExternal };  // who sends MAP/LOC/TAR/BEGIN

// Network of the episode. Robot i has address robot_base + i; every endpoint binds its own
// address, the UDP port is shared per episode (broadcast reaches every socket on it). The
// consistency of these fields with each other is checked by check_network (network_check.h).
struct NetworkSpec {
  int udp_port = 8025;                        // UDP_PORT of the thesis
  int tcp_port = 8100;                        // TCP_PORT of the thesis
  std::string host_address = "127.0.0.2";     // the host controller's address
  std::string robot_base = "127.0.0.10";      // address of robot 0; robot i = base + i
  std::string broadcast = "127.255.255.255";  // UDP broadcast address
  double loss = 0.0;                          // probability a datagram / connection is dropped
  HostKind host = HostKind::kBuiltIn;         // external: no built-in host, a program outside
                                              // the process drives the robots (realtime only)
  std::string bind;                           // "A-B" or "A": robot addresses on any interface,
                                              // robot_base = A ("" = the loopback layout)
  std::string allow_hosts;                    // CONTROL only from "CIDR[,CIDR]" ("" = everyone)
  int expected_robots = 0;                    // external host: team size each robot waits for
                                              // (0: whoever is known at BEGIN)
  std::string control_key_file;               // team key file (docs/security.md); "" = none
  std::string control_auth;                   // off, sign or require ("": require with a key)
};

// The radio between the episode's simulated endpoints (docs/radio.md, net/radio_model.h).
struct RadioSpec {
  std::string model = "perfect";  // perfect, disc, log-distance, or a preset (wifi,
                                  // range-and-bearing), as written
  net::RadioConfig config;        // resolved: the model's or preset's values, then the block's
                                  // fields (config.seed is derived from the run's seed)
  std::optional<Cell> host_cell;  // the built-in host's radio at this cell's centre (default:
                                  // the middle of the map's south edge)
  bool vfc = false;               // robots relay through virtual fusion centres (docs/radio.md)
};

// What files the episode writes and how.
struct OutputSpec {
  std::string dir = "out";        // output directory (created)
  bool trajectories = true;       // trajectories.csv
  bool messages = true;           // messages.jsonl (the tap)
  bool image = true;              // paths.png
  int image_width = 800;          // paths.png width in pixels
  int image_height = 960;         // paths.png height in pixels
  double sample_period_s = 0.05;  // trajectory sampling period (simulated seconds)
};

// When a target becomes known and how long it must be held (a mission, docs/missions.md).
struct TargetTiming {
  double appear_s = 0;   // simulated time at which it becomes known (0: at the start)
  double service_s = 0;  // how long a robot must stay on it for it to count as served
};

// How a mission re-decides (docs/missions.md).
enum class Replan {
  kNone,        // one decision round, as the thesis (the default)
  kOnIdle,      // the host sends the open targets (TAR) and BEGIN again when the team is idle
  kAutonomous,  // an idle robot starts the next round itself, no host after setup
  kOnChange,    // a new or cancelled target, a failed or recovered robot interrupts every robot
};

// The mission policy block.
struct MissionSpec {
  Replan replan = Replan::kNone;  // when the team decides again
  double serve_radius_m = 0;      // a target is held within this of its centre (0: reach radius)
  double silence_timeout_s = 30;  // sim s unheard after which a robot leaves the others' teams
};

// One event on the simulated timeline.
enum class EventKind { kFail, kRecover, kStall, kCancel, kLoss };
struct EventSpec {
  double at_s = 0;  // simulated time it happens
  EventKind kind = EventKind::kFail;
  int robot = -1;    // fail, recover, stall: the robot index
  int target = -1;   // cancel: the target index
  double for_s = 0;  // stall, loss: how long
  double p = 0;      // loss: drop probability of every datagram and message
};

struct Scenario {
  std::string name = "thesis-figure-24";  // free text, copied into result.json
  std::string arena = "thesis-10x8";      // arena model <models>/arenas/<name>.xml; its grid
                                          // (rows, cols, square) is declared in the file
  std::vector<RobotSpec> robots;          // at least one; distinct cells
  std::vector<Cell> targets;              // at least one; distinct cells inside the map
  AllocatorSpec allocator;                // who decides
  std::string planner = "auto";           // how robots drive: a name from `arena list`, or auto
                                          // (episode/planner_choice.h: by the occupancy map)
  std::uint64_t seed = 1;                 // every random draw of the run derives from it
  ClockSpec clock;                        // lockstep or realtime
  PhysicsSpec physics;                    // one model or tiles
  NetworkSpec network;                    // ports, addresses, loss
  RadioSpec radio;                        // range, walls, capacity (default: perfect)
  double time_limit_s = 300;              // simulated seconds before the episode is cut off
  double reach_radius_m = 0.10;           // a robot reached its target when its ground-truth
                                          // centre ends this close to the target cell's centre
  OutputSpec outputs;                     // files written
  std::vector<TargetTiming> timing;       // per target (empty, or one per target: all 0 = static)
  MissionSpec mission;                    // replan policy (none: the one-shot run)
  std::vector<EventSpec> events;          // failures, stalls, cancels, loss bursts, by at_s
};

// Target j's timing (the defaults when `timing` has no entry for it).
inline TargetTiming timing_of(const Scenario& s, std::size_t j) {
  return j < s.timing.size() ? s.timing[j] : TargetTiming{};
}
// The radius a mission judges service by: mission.serve_radius_m, or reach_radius_m if 0.
inline double serve_radius(const Scenario& s) {
  return s.mission.serve_radius_m > 0 ? s.mission.serve_radius_m : s.reach_radius_m;
}

}  // namespace garcia::episode
