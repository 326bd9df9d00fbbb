// The scenario's `radio` block <-> JSON (schemas/scenario.schema.json, docs/radio.md). Strict
// like the rest of scenario_json.h: every error throws std::invalid_argument naming the field.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "episode/json_fields.h"
#include "episode/scenario.h"

namespace garcia::episode {

// Sets the model (or a preset's whole configuration) by name; `field` names it in errors
// ("radio.model", "--radio").
void set_radio_model(RadioSpec* r, const std::string& name, const std::string& field);
// The "radio" field of the top-level object `top`, into `s`.
void read_radio(ObjectReader& top, Scenario* s);
// Ranges (net::check_radio_config) and the host cell; called by check_scenario.
void check_radio(const Scenario& s);
// Adds "radio" to `out` only when it differs from the perfect default.
void radio_to_json(const Scenario& s, nlohmann::json* out);

}  // namespace garcia::episode
