#include "episode/overrides.h"

#include <stdexcept>

#include "episode/arena_occupancy.h"
#include "episode/default_scenario.h"
#include "episode/mission_json.h"
#include "episode/network_check.h"
#include "episode/obstacle_check.h"
#include "episode/radio_json.h"
#include "episode/scenario_json.h"
#include "net/address.h"
#include "net/address_range.h"

namespace garcia::episode {

namespace {

// The clock and host options, which depend on each other.
void apply_clock_and_host(const ScenarioOverrides& o, Scenario* s) {
  if (o.rtf) {
    s->clock.rtf = *o.rtf;
    s->clock.mode = ClockMode::kRealtime;  // --rtf means paced, unless --clock says
  }
  if (o.clock) s->clock.mode = *o.clock;
  if (o.host) s->network.host = *o.host;
  if (o.host == HostKind::kExternal) {
    if (o.clock == ClockMode::kLockstep) {
      throw std::invalid_argument(
          "--host external needs --clock realtime: the lockstep clock cannot wait for a host "
          "outside this process (leave --clock out; --rtf sets the pace, default 1)");
    }
    s->clock.mode = ClockMode::kRealtime;
  }
  if (o.expected_robots) {
    if (s->network.host != HostKind::kExternal) {
      throw std::invalid_argument(
          "--expected-robots is for --host external (the built-in host "
          "knows the team); leave it out or add --host external");
    }
    s->network.expected_robots = *o.expected_robots;
  }
}

// --bind / --broadcast / --host-address / --allow-hosts; check_network checks them together.
void apply_addresses(const ScenarioOverrides& o, NetworkSpec* n) {
  if (o.broadcast) n->broadcast = *o.broadcast;
  if (o.host_address) n->host_address = *o.host_address;
  if (o.allow_hosts) n->allow_hosts = *o.allow_hosts;
  if (o.bind) {
    n->bind = *o.bind;
    n->robot_base = net::format_ipv4(net::parse_address_range(*o.bind).first);
  }
}

// Cells a random robot (facing North) or target may take: those no obstacle of the arena covers
// and the occupancy map leaves free (a robot can stand and turn there without touching
// anything), every cell with a hand-built catalog, which knows no models.
CellFilter robot_cells(const std::string& arena, const Catalog& c) {
  if (c.models_dir.empty()) return {};
  return [arena, dir = c.models_dir, map = arena_occupancy(arena, c.models_dir)](Cell cell) {
    return !map->blocked(cell) && start_covered_by(arena, dir, cell, "N").empty();
  };
}
CellFilter target_cells(const std::string& arena, const Catalog& c) {
  if (c.models_dir.empty()) return {};
  return [arena, dir = c.models_dir, map = arena_occupancy(arena, c.models_dir)](Cell cell) {
    return !map->blocked(cell) && target_covered_by(arena, dir, cell).empty();
  };
}

}  // namespace

Scenario apply_overrides(Scenario s, const ScenarioOverrides& o, const Catalog& catalog) {
  const std::string costs = o.costs ? *o.costs : s.allocator.costs;  // kept by a new allocator
  if (o.allocator) s.allocator = {*o.allocator, nlohmann::json::object(), ""};
  if (o.allocator_plugin) {
    if (!o.allocator) {
      s.allocator = {plugin_allocator_name(*o.allocator_plugin, "--allocator-plugin"),
                     nlohmann::json::object(), ""};
    }
    s.allocator.plugin = *o.allocator_plugin;
  }
  s.allocator.costs = costs;
  if (o.planner) s.planner = *o.planner;
  if (o.replan) {
    const std::optional<Replan> r = parse_replan(*o.replan);
    if (!r) {
      throw std::invalid_argument("--replan: '" + *o.replan +
                                  "' is not one of none, on-idle, autonomous, on-change");
    }
    s.mission.replan = *r;
  }
  if (o.tiles) s.physics.tiles = *o.tiles;
  if (o.physics_threads) s.physics.threads = *o.physics_threads;
  if (o.arena) s.arena = *o.arena;
  if (o.seed) s.seed = *o.seed;
  if (o.out) s.outputs.dir = *o.out;
  if (o.time_limit) s.time_limit_s = *o.time_limit;
  if (o.loss) s.network.loss = *o.loss;
  if (o.udp_port) s.network.udp_port = *o.udp_port;
  if (o.tcp_port) s.network.tcp_port = *o.tcp_port;
  if (o.no_image) s.outputs.image = false;
  if (o.radio) set_radio_model(&s.radio, *o.radio, "--radio");  // a preset resets the fields
  if (o.radio_range) s.radio.config.range_m = *o.radio_range;
  if (o.radio_capacity) s.radio.config.capacity_bps = *o.radio_capacity;
  if (o.radio_drop) s.radio.config.drop_prob = *o.radio_drop;
  if (o.radio_walls) s.radio.config.walls = true;
  apply_clock_and_host(o, &s);
  if (o.robots || o.targets) {
    // Random free cells need the arena's grid; an unknown arena is reported by check_against.
    std::optional<ArenaInfo> arena;
    try {
      arena = catalog.find_arena(s.arena);
    } catch (const std::invalid_argument&) {
    }
    if (!arena) check_against(s, catalog);  // throws, naming the problem
    if (o.robots) place_random_robots(&s, arena->grid, *o.robots, robot_cells(s.arena, catalog));
    if (o.targets) {
      place_random_targets(&s, arena->grid, *o.targets, target_cells(s.arena, catalog));
    }
  }
  apply_addresses(o, &s.network);
  check_network(s);
  check_scenario(s);
  check_against(s, catalog);
  return s;
}

}  // namespace garcia::episode
