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
#include "episode/scenario_json.h"

namespace garcia::episode {

// Each set member replaces the scenario's; the names are the `arena run` options. Most set one
// field each (field_options below: the option, the field and its note); the others say more
// than one field: allocator, allocator_plugin, robots, targets, radio, no_image.
struct ScenarioOverrides {
  std::optional<std::string> allocator;         // --allocator: name, params dropped
  std::optional<std::string> allocator_plugin;  // --allocator-plugin: its name unless --allocator
  std::optional<std::string> arena;
  std::optional<std::string> planner;
  std::optional<std::string> replan;
  std::optional<std::string> tiles;
  std::optional<int> physics_threads;
  std::optional<std::string> costs;
  std::optional<std::uint64_t> seed;
  std::optional<int> robots;   // --robots: this many at random free cells
  std::optional<int> targets;  // --targets: this many at random free cells
  std::optional<ClockMode> clock;
  std::optional<double> rtf;
  std::optional<std::string> out;
  std::optional<double> time_limit;
  std::optional<double> loss;
  std::optional<int> udp_port;
  std::optional<int> tcp_port;
  std::optional<HostKind> host;
  std::optional<int> expected_robots;
  std::optional<std::string> bind;
  std::optional<std::string> broadcast;
  std::optional<std::string> host_address;
  std::optional<std::string> allow_hosts;
  std::optional<std::string> control_key;   // --control-key FILE: network.control_key_file
  std::optional<std::string> control_auth;  // --control-auth off|sign|require
  std::optional<std::string> radio;         // --radio: radio.model (a preset: every field)
  std::optional<double> radio_range;
  std::optional<bool> radio_walls;
  std::optional<double> radio_capacity;
  std::optional<double> radio_drop;
  std::optional<double> radio_host_range;
  std::optional<bool> vfc;
  bool no_image = false;  // --no-image: outputs.image = false
};

// The options that set one scenario field each, in --help order: v(option, field path, member,
// note). The field's help and default come from scenario_fields.h; the note says what the
// option adds (apply_overrides' rules). O is ScenarioOverrides or const ScenarioOverrides.
template <class O, class V>
void field_options(O& o, V& v) {
  v("--arena", "arena", o.arena, "with --robots and --targets no scenario file is needed");
  v("--planner", "planner", o.planner, "");
  v("--replan", "mission.replan", o.replan, "");
  v("--tiles", "physics.tiles", o.tiles, "");
  v("--physics-threads", "physics.threads", o.physics_threads, "");
  v("--costs", "allocator.costs", o.costs, "kept when --allocator changes the allocator");
  v("--seed", "seed", o.seed, "");
  v("--clock", "clock.mode", o.clock, "");
  v("--rtf", "clock.rtf", o.rtf, "implies --clock realtime unless --clock says");
  v("--out", "outputs.dir", o.out, "");
  v("--time-limit", "time_limit_s", o.time_limit, "");
  v("--loss", "network.loss", o.loss, "");
  v("--udp-port", "network.udp_port", o.udp_port, "");
  v("--tcp-port", "network.tcp_port", o.tcp_port, "");
  v("--host", "network.host", o.host, "external implies the realtime clock");
  v("--expected-robots", "network.expected_robots", o.expected_robots, "needs --host external");
  v("--bind", "network.bind", o.bind, "");
  v("--broadcast", "network.broadcast", o.broadcast, "");
  v("--host-address", "network.host_address", o.host_address, "");
  v("--allow-hosts", "network.allow_hosts", o.allow_hosts, "");
  v("--control-key", "network.control_key_file", o.control_key,
    "a path from the current directory");
  v("--control-auth", "network.control_auth", o.control_auth, "");
  v("--radio-range", "radio.range_m", o.radio_range, "over --radio's preset");
  v("--radio-walls", "radio.walls", o.radio_walls, "over --radio's preset");
  v("--radio-capacity", "radio.capacity_bps", o.radio_capacity, "over --radio's preset");
  v("--radio-drop", "radio.drop_prob", o.radio_drop, "over --radio's preset");
  v("--radio-host-range", "radio.host_range_m", o.radio_host_range, "over --radio's preset");
  v("--vfc", "radio.vfc", o.vfc, "");
}

// `s` with the overrides applied, then checked (check_scenario, check_against `catalog`,
// check_network). Throws std::invalid_argument naming the option or field.
Scenario apply_overrides(Scenario s, const ScenarioOverrides& o, const Catalog& catalog);
// The same, kept as checked: run_episode then runs it without checking it again.
CheckedScenario apply_checked(Scenario s, const ScenarioOverrides& o, const Catalog& catalog);

}  // namespace garcia::episode
