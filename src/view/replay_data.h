// The replay page's data: an episode directory turned into the one JSON object the page's
// scripts read (src/view/replay_model.js documents the fields it uses). Trajectories and
// messages are column arrays (one array per field) so 100 robots and 100,000 messages stay a
// few megabytes; message text fields become indexes into string tables.
#pragma once

#include <nlohmann/json.hpp>

#include "view/arena_geometry.h"
#include "view/episode_files.h"

namespace garcia::view {

// Everything the page shows of `files` on `arena` (geometry of files.scenario's arena).
nlohmann::json replay_data(const EpisodeFiles& files, const ArenaGeometry& arena);

}  // namespace garcia::view
