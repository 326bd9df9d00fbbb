// The JSON of the MCAP recording's messages and their jsonschema schemas: Foxglove's
// PoseInFrame, SceneUpdate and Log (named as Foxglove names them, so Foxglove, Lichtblick and
// other viewers draw them), and this project's ProtocolMessage and MissionEvent.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "view/arena_geometry.h"
#include "view/episode_files.h"

namespace garcia::view {

// jsonschema text of each schema, by name: "foxglove.PoseInFrame", "foxglove.SceneUpdate",
// "foxglove.Log", "garcia.ProtocolMessage", "garcia.MissionEvent".
std::string mcap_schema(const std::string& name);

// {"sec", "nsec"} of a time in seconds (>= 0).
nlohmann::json foxglove_time(double t);
// A PoseInFrame in frame "world" at (x, y) on the floor, heading yaw.
nlohmann::json pose_in_frame(double t, double x, double y, double yaw);
// The arena as a SceneUpdate entity "arena": walls and obstacles (cubes, cylinders), the grid
// (a line list) and blocked cells (flat red cubes).
nlohmann::json arena_entity(const ArenaGeometry& a);
// The targets at time t as an entity "targets": one cylinder per target coloured by its state
// (grey: not yet known, orange: open, blue: assigned, green: served, dark: cancelled) and its
// number as a text. `states[j]` is the state name of target j.
nlohmann::json targets_entity(double t, const ArenaGeometry& a, const EpisodeFiles& f,
                              const std::vector<std::string>& states);
// A messages.jsonl record as a ProtocolMessage (the same fields).
nlohmann::json protocol_message(const TapLine& m);

}  // namespace garcia::view
