// Scenario <-> JSON (schemas/scenario.schema.json). Parsing is strict: a missing required field,
// a wrong type, an unknown field, a cell outside the map, two robots in one cell, a bad clock,
// rtf, loss rate, port or address all throw std::invalid_argument naming the field.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "episode/catalog.h"
#include "episode/scenario.h"

namespace garcia::episode {

// Parse and check everything that needs no catalog (types, ranges, two robots in one cell).
Scenario parse_scenario(const nlohmann::json& j);
// Read a scenario file (parse errors of the JSON itself also name the file and line).
Scenario load_scenario_file(const std::string& path);
// The allocator name the plugin at `path` exports (it is loaded to ask). Throws
// std::invalid_argument naming `field` when it cannot be loaded.
std::string plugin_allocator_name(const std::string& path, const std::string& field);
// Check the rules that need no catalog (also run by parse_scenario); call after editing.
void check_scenario(const Scenario& s);
// Check the names (arena, allocator, planner) against the catalog and every cell against the
// arena's grid; throws std::invalid_argument naming the field.
void check_against(const Scenario& s, const Catalog& catalog);
// Every check, in one order: the network as a whole (check_network, whose messages name the
// `arena run` options), the rules that need no catalog, then the names and cells against the
// catalog. The one validation of apply_overrides and run_episode.
void validate_scenario(const Scenario& s, const Catalog& catalog);

// A scenario that passed validate_scenario against a catalog, and so needs no second check:
// what apply_checked (overrides.h) returns and run_episode takes as it is.
class CheckedScenario {
 public:
  const Scenario& scenario() const { return s_; }  // the scenario checked

 private:
  friend CheckedScenario check_scenario_against(Scenario s, const Catalog& catalog);
  explicit CheckedScenario(Scenario s) : s_(std::move(s)) {}
  Scenario s_;
};
// `s` checked (validate_scenario); throws std::invalid_argument naming the field or option.
CheckedScenario check_scenario_against(Scenario s, const Catalog& catalog);

nlohmann::json to_json(const Scenario& s);  // full form, every field written out
nlohmann::json to_json(const Cell& c);      // {"row": r, "col": c} (records_json.cc)

const char* to_string(ClockMode k);  // "lockstep" / "realtime"
const char* to_string(HostKind k);   // "built-in" / "external"
// Address of robot i (robot_base + i); throws if the last octet would pass 254.
std::string robot_address(const NetworkSpec& net, int i);

}  // namespace garcia::episode
