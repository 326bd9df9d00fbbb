// replay.html: one self-contained page (styles, scripts and data inline, nothing from the
// network) that replays an episode directory: the arena top-down and the message timeline on
// one clock, a side panel, and #replay-state for scripts (docs/replay.md).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace garcia::view {

// The page for `data` (replay_data.h), titled `title`.
std::string replay_page_html(const std::string& title, const nlohmann::json& data);

// Reads the episode directory `dir`, writes the page to `out` ("" = dir/replay.html) and
// returns its path; `models_dir` "" = the default. Throws std::runtime_error naming the file.
std::string write_replay_page(const std::string& dir, const std::string& out = "",
                              const std::string& models_dir = "");

}  // namespace garcia::view
