#include "episode/overrides.h"

#include <stdexcept>
#include <string>
#include <type_traits>

#include "episode/arena_occupancy.h"
#include "episode/default_scenario.h"
#include "episode/json_fields.h"
#include "episode/mission_json.h"
#include "episode/network_check.h"
#include "episode/obstacle_check.h"
#include "episode/radio_spec.h"
#include "episode/scenario_fields.h"
#include "episode/scenario_json.h"
#include "net/address.h"
#include "net/address_range.h"

namespace garcia::episode {

namespace {

// Sets the field at `path` to an option's value (the same type, or an enum's name).
template <class T>
class FieldSetter {
 public:
  FieldSetter(std::string path, const T& value, const char* option, std::string prefix = "")
      : path_(std::move(path)), value_(value), option_(option), prefix_(std::move(prefix)) {}

  template <class U>
  void operator()(const char* key, U& member, const char*, const Field& = {}) {
    if (join_path(prefix_, key) != path_) return;
    found_ = true;
    if constexpr (std::is_same_v<U, T>) {
      member = value_;
    } else if constexpr (NamedEnum<U> && std::is_same_v<T, std::string>) {
      const std::optional<U> e = enum_from_name<U>(value_);
      if (!e) {
        throw std::invalid_argument(std::string(option_) + ": '" + value_ + "' is not one of " +
                                    enum_choices<U>(", ", ", "));
      }
      member = *e;
    } else {
      throw std::logic_error(std::string(option_) + ": its value is not of the type of " + path_);
    }
  }
  template <class B>
  void object(const char* key, B& block, const char*, const Field& = {}) {
    if constexpr (!OptionalBlock<B>) {  // no option sets a block that may be absent
      const std::string at = join_path(prefix_, key);
      if (path_.compare(0, at.size() + 1, at + ".") != 0) return;
      FieldSetter inner(path_, value_, option_, at);
      fields(block, inner);
      found_ = found_ || inner.found_;
    }
  }
  template <class E>
  void list(const char*, std::vector<E>&, const char*, const Field& = {}) {}  // no option sets
  void targets(const char*, std::vector<Cell>&, std::vector<TargetTiming>&, const char*,
               const Field& = {}) {}  // an array entry

  bool found() const { return found_; }

 private:
  std::string path_;    // the field set
  const T& value_;      // its new value
  const char* option_;  // the option, for messages
  std::string prefix_;  // path of the block visited
  bool found_ = false;
};

// Each field option that is set, into its field (field_options).
void apply_field_options(const ScenarioOverrides& o, Scenario* s) {
  auto set = [s](const char* option, const char* path, const auto& value, const char*) {
    if (!value) return;
    FieldSetter setter(path, *value, option);
    fields(*s, setter);
    if (!setter.found()) throw std::logic_error(std::string(option) + ": no field " + path);
  };
  field_options(o, set);
}

// The rules of the options that imply another field or need one.
void apply_option_rules(const ScenarioOverrides& o, Scenario* s) {
  if (o.rtf && !o.clock) s->clock.mode = ClockMode::kRealtime;  // --rtf means paced
  if (o.host == HostKind::kExternal) {
    if (o.clock == ClockMode::kLockstep) {
      throw std::invalid_argument(
          "--host external needs --clock realtime: the lockstep clock cannot wait for a host "
          "outside this process (leave --clock out; --rtf sets the pace, default 1)");
    }
    s->clock.mode = ClockMode::kRealtime;
  }
  if (o.expected_robots && s->network.host != HostKind::kExternal) {
    throw std::invalid_argument(
        "--expected-robots is for --host external (the built-in host "
        "knows the team); leave it out or add --host external");
  }
  if (o.no_image) s->outputs.image = false;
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
  return apply_checked(std::move(s), o, catalog).scenario();
}

CheckedScenario apply_checked(Scenario s, const ScenarioOverrides& o, const Catalog& catalog) {
  if (o.allocator) s.allocator = {*o.allocator, nlohmann::json::object(), "", s.allocator.costs};
  if (o.allocator_plugin) {
    if (!o.allocator) {
      s.allocator = {plugin_allocator_name(*o.allocator_plugin, "--allocator-plugin"),
                     nlohmann::json::object(), "", s.allocator.costs};
    }
    s.allocator.plugin = *o.allocator_plugin;
  }
  if (o.radio) set_radio_model(&s.radio, *o.radio, "--radio");  // --radio-* apply over it
  apply_field_options(o, &s);
  apply_option_rules(o, &s);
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
  if (o.bind) s.network.robot_base = net::format_ipv4(net::parse_address_range(*o.bind).first);
  return check_scenario_against(std::move(s), catalog);
}

}  // namespace garcia::episode
