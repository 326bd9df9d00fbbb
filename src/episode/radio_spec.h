// The scenario's radio block (scenario.h RadioSpec, docs/radio.md): its fields are declared in
// scenario_fields.h like every other; this resolves its model or preset and checks it. A preset
// sets every field; the fields given beside it (in the block, or as --radio-* options) override
// the preset's. Errors throw std::invalid_argument naming the field or option.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "episode/scenario.h"

namespace garcia::episode {

// Sets the model and the whole configuration to the model's or preset's (`name`), keeping the
// host cell; `field` names it in errors ("radio.model", "--radio").
void set_radio_model(RadioSpec* r, const std::string& name, const std::string& field);
// `r` as read from the scenario's "radio" object `block`: the block read again over the values
// of the model it names, so its fields override a preset's (parse_scenario calls it).
void resolve_radio(const nlohmann::json& block, RadioSpec* r);
// Ranges (net::check_radio_config) and the host cell; called by check_scenario.
void check_radio(const Scenario& s);

}  // namespace garcia::episode
