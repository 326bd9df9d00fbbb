#include "episode/scenario_json.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "alloc/registry.h"
#include "agents/pref_costs.h"
#include "episode/field_json.h"
#include "episode/json_fields.h"
#include "episode/mission_json.h"
#include "episode/network_check.h"
#include "episode/obstacle_check.h"
#include "episode/planner_choice.h"
#include "episode/radio_spec.h"
#include "episode/records_json.h"
#include "episode/unknown_fields.h"
#include "net/address.h"
#include "net/address_range.h"
#include "physics/generated_arena.h"
#include "physics/tile_layout.h"

namespace garcia::episode {

using nlohmann::json;

namespace {

constexpr const char* kWhat = "scenario";
constexpr int kMaxRowsCols = 100;  // MAX_ROWS_COLS of the thesis

[[noreturn]] void bad(const std::string& field, const std::string& message) {
  throw std::invalid_argument(std::string(kWhat) + ": " + field + ": " + message);
}

// Parses a dotted IPv4 quad; false if malformed.
bool parse_ipv4(const std::string& s, std::array<int, 4>* out) {
  std::istringstream in(s);
  for (int i = 0; i < 4; ++i) {
    std::string part;
    if (!std::getline(in, part, i < 3 ? '.' : '\n')) return false;
    if (part.empty() || part.size() > 3) return false;
    for (char c : part) {
      if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    }
    (*out)[static_cast<std::size_t>(i)] = std::stoi(part);
    if ((*out)[static_cast<std::size_t>(i)] > 255) return false;
  }
  std::string rest;
  return !std::getline(in, rest) || rest.empty();
}

void check_cell_range(const Cell& c, const std::string& path) {
  if (c.row < 0 || c.row >= kMaxRowsCols) {
    bad(join_path(path, "row"), std::to_string(c.row) + " is not a row (0..99)");
  }
  if (c.col < 0 || c.col >= kMaxRowsCols) {
    bad(join_path(path, "col"), std::to_string(c.col) + " is not a column (0..99)");
  }
}

void check_cell_in(const Cell& c, const maps::GridSpec& g, const std::string& arena,
                   const std::string& path) {
  if (c.row >= g.rows) {
    bad(join_path(path, "row"), std::to_string(c.row) + " is outside the map (rows 0.." +
                                    std::to_string(g.rows - 1) + " of arena " + arena + ")");
  }
  if (c.col >= g.cols) {
    bad(join_path(path, "col"), std::to_string(c.col) + " is outside the map (cols 0.." +
                                    std::to_string(g.cols - 1) + " of arena " + arena + ")");
  }
}

void check_address(const std::string& value, const std::string& field) {
  std::array<int, 4> q{};
  if (!parse_ipv4(value, &q)) bad(field, "'" + value + "' is not a dotted IPv4 address");
}

void check_port(int port, const std::string& field) {
  if (port < 1 || port > 65535) bad(field, std::to_string(port) + " is not a port (1..65535)");
}

}  // namespace

const char* to_string(ClockMode k) {
  return enum_name(k);
}

const char* to_string(HostKind k) {
  return enum_name(k);
}

std::string robot_address(const NetworkSpec& net, int i) {
  std::array<int, 4> q{};
  if (!parse_ipv4(net.robot_base, &q)) {
    bad("network.robot_base", "'" + net.robot_base + "' is not a dotted IPv4 address");
  }
  if (q[3] + i > 254) {
    bad("network.robot_base", "robot " + std::to_string(i) + " would get last octet " +
                                  std::to_string(q[3] + i) + " (> 254); lower the base address");
  }
  return std::to_string(q[0]) + "." + std::to_string(q[1]) + "." + std::to_string(q[2]) + "." +
         std::to_string(q[3] + i);
}

void check_scenario(const Scenario& s) {
  if (s.arena.empty()) bad("arena", "must not be empty");
  if (s.robots.empty()) bad("robots", "needs at least one robot");
  if (s.targets.empty()) bad("targets", "needs at least one target");
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const std::string path = index_path("robots", i);
    check_cell_range(s.robots[i].cell, path);
    for (std::size_t k = 0; k < i; ++k) {
      if (s.robots[k].cell == s.robots[i].cell) {
        bad(path, "two robots in one cell: robots[" + std::to_string(k) + "] is already at (" +
                      std::to_string(s.robots[i].cell.row) + ", " +
                      std::to_string(s.robots[i].cell.col) + ")");
      }
    }
  }
  for (std::size_t j = 0; j < s.targets.size(); ++j) {
    const std::string path = index_path("targets", j);
    check_cell_range(s.targets[j], path);
    for (std::size_t k = 0; k < j; ++k) {
      if (s.targets[k] == s.targets[j]) {
        bad(path, "two targets in one cell: targets[" + std::to_string(k) + "] is the same cell");
      }
    }
  }
  if (s.allocator.name.empty()) bad("allocator.name", "must not be empty");
  if (!s.allocator.params.is_object()) bad("allocator.params", "must be an object");
  if (!agents::is_cost_name(s.allocator.costs)) {
    bad("allocator.costs", "'" + s.allocator.costs + "' is not a cost; use euclidean or path");
  }
  if (s.planner.empty()) bad("planner", "must not be empty");
  if (const std::string e = TileLayout::text_error(s.physics.tiles); !e.empty()) {
    bad("physics.tiles", e);
  }
  if (s.physics.threads < 1 || s.physics.threads > 64) {
    bad("physics.threads", "must be 1 to 64, got " + std::to_string(s.physics.threads));
  }
  if (!std::isfinite(s.clock.rtf) || s.clock.rtf <= 0 || s.clock.rtf > 10000) {
    bad("clock.rtf",
        "must be a real-time factor in (0, 10000], got " + std::to_string(s.clock.rtf));
  }
  const NetworkSpec& n = s.network;
  check_port(n.udp_port, "network.udp_port");
  check_port(n.tcp_port, "network.tcp_port");
  check_address(n.host_address, "network.host_address");
  check_address(n.robot_base, "network.robot_base");
  check_address(n.broadcast, "network.broadcast");
  robot_address(n, static_cast<int>(s.robots.size()) - 1);  // throws if the block overflows
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    if (robot_address(n, static_cast<int>(i)) == n.host_address) {
      bad("network.host_address", n.host_address + " is also the address of robot " +
                                      std::to_string(i) + "; move host_address or robot_base");
    }
  }
  if (n.expected_robots < 0 || n.expected_robots > 1000) {
    bad("network.expected_robots",
        "must be a team size in 0..1000, got " + std::to_string(n.expected_robots));
  }
  if (!std::isfinite(n.loss) || n.loss < 0 || n.loss >= 1) {
    bad("network.loss", "a loss rate is a probability in [0, 1), got " + std::to_string(n.loss));
  }
  if (!(s.time_limit_s > 0) || s.time_limit_s > 1e6) {
    bad("time_limit_s", "must be in (0, 1e6] simulated seconds");
  }
  if (!(s.reach_radius_m > 0) || s.reach_radius_m > 10) {
    bad("reach_radius_m", "must be in (0, 10] metres, got " + std::to_string(s.reach_radius_m));
  }
  const OutputSpec& o = s.outputs;
  if (o.dir.empty()) bad("outputs.dir", "must not be empty");
  if (o.image_width < 160 || o.image_width > 8192) bad("outputs.image_width", "must be 160..8192");
  if (o.image_height < 120 || o.image_height > 8192)
    bad("outputs.image_height", "must be 120..8192");
  if (!(o.sample_period_s >= 0.002 && o.sample_period_s <= 10)) {
    bad("outputs.sample_period_s", "must be in [0.002, 10] seconds");
  }
  check_mission(s);
  check_radio(s);
}

// Every field as scenario_fields.h declares it, then what depends on another field: a radio
// preset under the radio fields given beside it; an external host without clock.mode runs
// realtime; a bind range without robot_base puts robot 0 on its first address.
Scenario parse_scenario(const json& j) {
  reject_unknown_scenario_fields(j);  // before any read: a typo is named, not "missing field"
  Scenario s;
  ObjectReader r(j, kWhat, "");
  std::set<std::string> given;
  FieldReader reader(r, &given);
  fields(s, reader);
  r.reject_unknown();
  if (given.count("radio")) resolve_radio(j.at("radio"), &s.radio);
  if (s.network.host == HostKind::kExternal && given.count("clock.mode") == 0) {
    s.clock.mode = ClockMode::kRealtime;
  }
  if (!s.network.bind.empty() && given.count("network.robot_base") == 0) {
    try {  // robot 0 gets the range's first address; check_network checks the rest
      s.network.robot_base = net::format_ipv4(net::parse_address_range(s.network.bind).first);
    } catch (const std::invalid_argument& e) {
      bad("network.bind", e.what());
    }
  }
  check_scenario(s);
  return s;
}

std::string plugin_allocator_name(const std::string& path, const std::string& field) {
  try {
    alloc::AllocatorRegistry registry;
    return registry.load_plugin(path);
  } catch (const std::exception& e) {
    throw std::invalid_argument("scenario: " + field + ": " + e.what());
  }
}

Scenario load_scenario_file(const std::string& path) {
  const json j = read_json_file(path, "scenario");
  try {
    Scenario s = parse_scenario(j);
    // A relative plugin path is the scenario file's neighbour, wherever the run starts.
    if (!s.allocator.plugin.empty() && std::filesystem::path(s.allocator.plugin).is_relative()) {
      s.allocator.plugin =
          (std::filesystem::path(path).parent_path() / s.allocator.plugin).lexically_normal();
    }
    // So is a relative control key file.
    std::string& key = s.network.control_key_file;
    if (!key.empty() && std::filesystem::path(key).is_relative()) {
      key = (std::filesystem::path(path).parent_path() / key).lexically_normal();
    }
    return s;
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) + " (in " + path + ")");
  }
}

void check_against(const Scenario& s, const Catalog& catalog) {
  auto check = [](const std::string& value, const std::vector<std::string>& known,
                  const std::string& field, const char* kind) {
    if (std::find(known.begin(), known.end(), value) != known.end()) return;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    bad(field, "unknown " + std::string(kind) + " '" + value + "' (known: " +
                   (list.empty() ? std::string("none") : list) + "; see `arena list`)");
  };
  std::optional<ArenaInfo> arena;
  try {
    arena = catalog.find_arena(s.arena);
  } catch (const std::invalid_argument& e) {
    bad("arena", e.what());
  }
  if (!arena) {
    std::vector<std::string> arenas;
    for (const ArenaInfo& a : catalog.arenas) arenas.push_back(a.name);
    arenas.push_back(std::string(kGeneratedArenaPattern) + " (generated)");
    check(s.arena, arenas, "arena", "arena");
  }
  if (s.allocator.plugin.empty()) {
    check(s.allocator.name, catalog.allocators, "allocator.name", "allocator");
  } else if (const std::string name = plugin_allocator_name(s.allocator.plugin, "allocator.plugin");
             name != s.allocator.name) {
    bad("allocator.name", "is '" + s.allocator.name + "', but the plugin " + s.allocator.plugin +
                              " exports '" + name + "'; name it so");
  }
  std::vector<std::string> planners = catalog.planners;
  planners.push_back(kAutoPlanner);
  check(s.planner, planners, "planner", "planner");
  const maps::GridSpec& g = arena->grid;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    check_cell_in(s.robots[i].cell, g, s.arena, index_path("robots", i));
  }
  for (std::size_t j = 0; j < s.targets.size(); ++j) {
    check_cell_in(s.targets[j], g, s.arena, index_path("targets", j));
  }
  if (s.radio.host_cell) check_cell_in(*s.radio.host_cell, g, s.arena, "radio.host_cell");
  if (!catalog.models_dir.empty()) check_obstacles(s, catalog.models_dir);
}

void validate_scenario(const Scenario& s, const Catalog& catalog) {
  check_network(s);
  check_scenario(s);
  check_against(s, catalog);
}

CheckedScenario check_scenario_against(Scenario s, const Catalog& catalog) {
  validate_scenario(s, catalog);
  return CheckedScenario(std::move(s));
}

json to_json(const Scenario& s) {
  json out = json::object();
  FieldWriter writer(&out);
  fields(s, writer);
  return out;
}

}  // namespace garcia::episode
