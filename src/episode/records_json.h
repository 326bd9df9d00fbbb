// The JSON of the records every report shares, one shape each, and the one reader/writer of
// JSON files: result.json (result_json.h), the sweep, `arena render` and the agent report of
// `arena agent --result` (cli/agent_report.h) all go through these.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "agents/agent_result.h"
#include "episode/result.h"
#include "net/message.h"
#include "physics/robot_hardware.h"

namespace garcia::episode {

nlohmann::json to_json(const Cell& c);                 // {"row": r, "col": c}
nlohmann::json wire_cell_json(const net::Cell& c);     // [row, col] as LOC carries it; null unset
BehaviourOut behaviour_out(const BehaviorResult& b);   // a finished behaviour, times in seconds
nlohmann::json to_json(const BehaviourOut& b);         // {"kind","param","status","started_s",
                                                       //  "ended_s"} (result.json's shape)
nlohmann::json to_json(const CollisionOut& c);         // {"time_s", "a", "b"}
nlohmann::json to_json(const FallOut& f);              // {"time_s", "robot"}
nlohmann::json to_json(const agents::DecisionRecord& d);  // one decision of one robot, every
                                                          // field, behaviours as above

// The JSON in `path`. Throws std::runtime_error "<what>: cannot open '<path>': <strerror>"
// (or "... is a directory"; plus `hint`) and std::invalid_argument "<what>: <path> is not valid JSON: ..." -- both name the file.
nlohmann::json read_json_file(const std::string& path, const std::string& what,
                              const std::string& hint = "");
// Writes `j` to `path` (pretty, trailing newline). Throws std::runtime_error naming the file.
void write_json_file(const std::string& path, const nlohmann::json& j);

}  // namespace garcia::episode
