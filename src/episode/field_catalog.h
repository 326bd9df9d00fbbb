// The scenario's fields as a list (scenario_fields.h walked once): each field's path, help, kind
// and value, for help texts and the schema test; and the registry names help texts cite.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "episode/scenario.h"

namespace garcia::episode {

// One declared field.
struct FieldInfo {
  std::string path;                  // "network.udp_port"; array entries "robots[].row"
  std::string help;                  // its help line (registries not yet expanded)
  std::string kind;                  // "string", "integer", "number", "boolean", "object"
                                     // (a block or free-form JSON), "array" or "enum"
  std::vector<std::string> choices;  // an enum's names, in order
  nlohmann::json value;              // its value in the scenario listed (enums by name)
};

// Every field of `values`, blocks before their fields, in declaration order. An array's entry
// fields are listed once, from a default entry, so every event field appears.
std::vector<FieldInfo> list_fields(const Scenario& values);
// The field of that path in `fields`; throws std::logic_error if none (a typo in the code).
const FieldInfo& field_at(const std::vector<FieldInfo>& all, const std::string& path);

// `help` with {allocators}, {planners} and {arenas} replaced by the names in the registries
// ("a, b or c (`arena list KIND`)"); arenas are the files under `models_dir`/arenas.
std::string expand_registries(std::string help, const std::string& models_dir);
// A value as help texts show it: strings bare, numbers as %g, booleans true/false.
std::string value_text(const nlohmann::json& value);

}  // namespace garcia::episode
