// The JSON report `arena agent --result FILE` writes: what one standalone robot did (its
// decisions with the assignment it derived, its final LOC, its endpoint's counters). The
// records inside (decisions, behaviours, cells) have the shapes of episode/records_json.h.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "agents/agent_result.h"
#include "episode/records_json.h"
#include "net/endpoint.h"

namespace garcia::cli {

nlohmann::json agent_result_json(const agents::AgentResult& r);   // decisions, final LOC, ...
nlohmann::json endpoint_stats_json(const net::EndpointStats& s);  // sent/received/refused...
using episode::write_json_file;  // pretty, trailing newline; throws naming the file

}  // namespace garcia::cli
