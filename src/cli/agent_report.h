// The JSON report `arena agent --result FILE` writes: what one standalone robot did (its
// decisions with the assignment it derived, its final LOC, its endpoint's counters).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "agents/agent_result.h"
#include "net/endpoint.h"

namespace garcia::cli {

nlohmann::json agent_result_json(const agents::AgentResult& r);   // decisions, final LOC, ...
nlohmann::json endpoint_stats_json(const net::EndpointStats& s);  // sent/received/refused...
// Write `j` to `path` (pretty, trailing newline). Throws std::runtime_error if it cannot.
void write_json_file(const std::string& path, const nlohmann::json& j);

}  // namespace garcia::cli
