// The mission parts of a scenario (schemas/scenario.schema.json, docs/missions.md): per-target
// appear_s / service_s, the `mission` block and the `events` timeline, checked as a whole
// (their fields are read and written with the others: scenario_fields.h). Every error throws
// std::invalid_argument naming the field.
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

// Ranges and cross-references (an event's robot or target index, a recover after a fail);
// called by check_scenario. Throws naming the field ("events[2].robot").
void check_mission(const Scenario& s);
// True when the scenario is more than the thesis's one-shot run: a replan policy, a target
// appearing later or held for a while, or an event.
bool is_mission(const Scenario& s);

}  // namespace garcia::episode
