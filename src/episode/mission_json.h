// The mission parts of a scenario <-> JSON (schemas/scenario.schema.json, docs/missions.md):
// per-target appear_s / service_s, the `mission` block and the `events` timeline. Strict like
// the rest of scenario_json.h: every error throws std::invalid_argument naming the field.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "episode/json_fields.h"
#include "episode/scenario.h"

namespace garcia::episode {

const char* to_string(Replan r);     // "none", "on-idle", "autonomous", "on-change"
const char* to_string(EventKind k);  // "fail", "recover", "stall", "cancel", "loss"
std::optional<Replan> parse_replan(const std::string& name);  // nullopt: not a policy

// One entry of "targets": {"row", "col", "appear_s"?, "service_s"?}; fills `timing`.
Cell read_target(const nlohmann::json& j, const std::string& path, TargetTiming* timing);
// The "mission" and "events" fields of the top-level object `top`, into `s`.
void read_mission(ObjectReader& top, Scenario* s);
// Ranges and cross-references (an event's robot or target index, a recover after a fail);
// called by check_scenario. Throws naming the field ("events[2].robot").
void check_mission(const Scenario& s);
// Adds appear_s/service_s to `targets` entries and the "mission"/"events" fields to `out`, each
// only when it differs from the default (a scenario without a mission reads as before).
void mission_to_json(const Scenario& s, nlohmann::json* out);
// True when the scenario is more than the thesis's one-shot run: a replan policy, a target
// appearing later or held for a while, or an event.
bool is_mission(const Scenario& s);

}  // namespace garcia::episode
