// An episode's output directory read back (what `arena run` wrote): result.json with its
// scenario, trajectories.csv and messages.jsonl, checked, for the replay page and the MCAP
// export. Every problem throws std::runtime_error naming the file (and line) and what to do.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "episode/scenario.h"
#include "episode/trajectory_csv.h"

namespace garcia::view {

// One line of messages.jsonl (net/tap.h's record as written).
struct TapLine {
  double sim_s = 0;      // simulated time
  double wall_s = 0;     // wall seconds since the tap started
  std::string at;        // endpoint that saw it
  std::string src, dst;  // sender and destination addresses
  std::string transport;  // "udp" or "tcp"
  std::size_t bytes = 0;  // size on the wire
  std::string type;       // qualified type
  std::string verdict;    // sent, received, dropped, ...
  std::string reason;     // why, or ""
};

struct EpisodeFiles {
  std::string dir;                                  // the directory
  nlohmann::json result;                            // result.json
  episode::Scenario scenario;                       // its "scenario" section, parsed
  std::vector<episode::TrajectorySample> samples;   // trajectories.csv, file order
  std::vector<TapLine> messages;                    // messages.jsonl, file order
  bool has_messages = false;                        // messages.jsonl existed
};

// Reads `dir`. result.json and trajectories.csv are required; messages.jsonl may be absent
// (outputs.messages false): then there are no messages.
EpisodeFiles read_episode_dir(const std::string& dir);

// Parses messages.jsonl at `path`; throws naming the line of a malformed record.
std::vector<TapLine> read_messages_jsonl(const std::string& path);

}  // namespace garcia::view
