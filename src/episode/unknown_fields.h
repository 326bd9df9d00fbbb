// Unknown keys in a user file's JSON objects, refused before any field is read: a misspelled
// "colum" is named as unknown (with the known key it is closest to) instead of surfacing later
// as "col: missing field". Errors throw std::invalid_argument naming the field's path.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace garcia::episode {

// The known key closest to `key` (a small edit distance, or one a prefix of the other), or ""
// when none is close enough to suggest.
std::string nearest_key(const std::string& key, const std::vector<std::string>& known);

// Throws "<what>: <path>.<key>: unknown field (did you mean 'x'?; allowed here: ...)" for the
// first key of object `j` not in `known`. Does nothing when `j` is not an object (the reader
// says what it should be).
void reject_unknown_keys(const nlohmann::json& j, const std::string& what, const std::string& path,
                         const std::vector<std::string>& known);

// Checks every object of a scenario (the top level, robots[i], targets[i], allocator, clock,
// physics, network, outputs, mission, radio, events[i]) against the fields a scenario may hold
// (schemas/scenario.schema.json). allocator.params is the allocator's own and is not checked.
void reject_unknown_scenario_fields(const nlohmann::json& j);

// The objects reject_unknown_scenario_fields checks and their keys, for tests: pairs of a path
// pattern ("", "robots[]", "allocator", ...) and its known keys.
const std::vector<std::pair<std::string, std::vector<std::string>>>& scenario_field_table();

}  // namespace garcia::episode
