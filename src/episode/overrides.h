// Changes to a scenario asked for outside it (`arena run` options, sweep points), applied by
// one function so every caller gets the same policy and the same errors:
//
//   ScenarioOverrides o;
//   o.robots = 5;                      // 5 robots at random free cells (from the seed)
//   o.host = HostKind::kExternal;      // implies the realtime clock
//   Scenario s = apply_overrides(default_scenario(), o, builtin_catalog(models));
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "episode/catalog.h"
#include "episode/scenario.h"

namespace garcia::episode {

// Each set field replaces the scenario's; the names are the `arena run` options.
struct ScenarioOverrides {
  std::optional<std::string> allocator;         // --allocator: name, params dropped
  std::optional<std::string> allocator_plugin;  // --allocator-plugin: its name unless --allocator
  std::optional<std::string> arena;             // --arena: a name from `arena list arenas`
  std::optional<std::string> planner;           // --planner (a name, or auto)
  std::optional<std::string> replan;            // --replan: mission.replan (a policy name)
  std::optional<std::string> tiles;             // --tiles: physics.tiles
  std::optional<int> physics_threads;           // --physics-threads: physics.threads
  std::optional<std::string> costs;             // --costs: allocator.costs
  std::optional<std::uint64_t> seed;            // --seed
  std::optional<int> robots;                    // --robots: this many at random free cells
  std::optional<int> targets;                   // --targets: this many at random free cells
  std::optional<ClockMode> clock;               // --clock
  std::optional<double> rtf;                    // --rtf (implies realtime unless clock is set)
  std::optional<std::string> out;               // --out: outputs.dir
  std::optional<double> time_limit;             // --time-limit: time_limit_s
  std::optional<double> loss;                   // --loss: network.loss
  std::optional<int> udp_port;                  // --udp-port
  std::optional<int> tcp_port;                  // --tcp-port
  std::optional<HostKind> host;                 // --host (external implies realtime)
  std::optional<int> expected_robots;           // --expected-robots (external host only)
  std::optional<std::string> bind;              // --bind A-B: robot_base = A
  std::optional<std::string> broadcast;         // --broadcast
  std::optional<std::string> host_address;      // --host-address
  std::optional<std::string> allow_hosts;       // --allow-hosts CIDR[,CIDR]
  std::optional<std::string> radio;             // --radio: radio.model (a model or preset)
  std::optional<double> radio_range;            // --radio-range: radio.range_m
  std::optional<double> radio_capacity;         // --radio-capacity: radio.capacity_bps
  std::optional<double> radio_drop;             // --radio-drop: radio.drop_prob
  bool radio_walls = false;                     // --radio-walls: radio.walls = true
  bool no_image = false;                        // --no-image: outputs.image = false
};

// `s` with the overrides applied, then checked (check_scenario, check_against `catalog`,
// check_network). Throws std::invalid_argument naming the option or field.
Scenario apply_overrides(Scenario s, const ScenarioOverrides& o, const Catalog& catalog);

}  // namespace garcia::episode
