// EpisodeResult -> result.json (schemas/result.schema.json), and the list of fields that
// identical lockstep runs may differ in.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "episode/result.h"

namespace garcia::episode {

nlohmann::json to_json(const EpisodeResult& r);  // the result.json document
// Write result.json into `dir` (created if missing); throws std::runtime_error on I/O errors.
void write_result_json(const EpisodeResult& r, const std::string& dir);

// JSON pointers of the fields identical lockstep runs may differ in: wall-clock times and the
// output directory ("/wall_time_s", "/rtf", ...).
const std::vector<std::string>& run_dependent_fields();
// A copy of a result.json document without those fields (for comparisons).
nlohmann::json without_run_dependent(const nlohmann::json& result);

}  // namespace garcia::episode
