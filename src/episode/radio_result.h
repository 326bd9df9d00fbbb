// The result's radio section (result.h RadioOut, docs/radio.md): what the radio lost, by
// reason, and each robot's partial information -- the team it decided with and how old the
// newest message from each teammate was at each decision.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agents/agent_result.h"
#include "episode/result.h"
#include "net/tap.h"

namespace garcia::episode {

// Null when the scenario's radio is perfect. `results[i]` is robot i's (address addresses[i]).
std::optional<RadioOut> radio_out(const Scenario& s, const std::vector<agents::AgentResult>& results,
                                  const std::vector<std::string>& addresses,
                                  const net::TapCounters& tap);
nlohmann::json to_json(const RadioOut& r);  // result.json's "radio"

}  // namespace garcia::episode
