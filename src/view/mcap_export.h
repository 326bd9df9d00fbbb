// An episode directory as an MCAP recording (json messages, jsonschema schemas), for robotics
// viewers (Foxglove, Lichtblick) and MCAP tools. Channels (docs/replay.md):
//   /robots/r<i>/pose       foxglove.PoseInFrame  one per trajectories.csv row of robot i
//   /robots/r<i>/odometry   foxglove.PoseInFrame  the same rows' odometry
//   /scene                  foxglove.SceneUpdate  the arena at 0 s, the targets at each change
//   /protocol               garcia.ProtocolMessage one per messages.jsonl record
//   /log                    foxglove.Log          decision, collisions, falls, stops, outcome
//   /mission/events         garcia.MissionEvent   target and scenario events, failures
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "mcap/compression.h"

namespace garcia::view {

struct McapExportOptions {
  mcap::Compression compression = mcap::Compression::kZstd;  // of each chunk
  std::size_t chunk_size = 1 << 20;  // uncompressed bytes per chunk
  std::string models_dir;            // "" = the default models directory
};

struct McapExportReport {
  std::map<std::string, std::uint64_t> per_topic;  // messages written per topic
  std::uint64_t messages = 0;                      // all of them
  std::uint32_t chunks = 0;                        // chunks written
};

// Reads the episode directory `dir` and writes `path`. Throws std::runtime_error naming the
// file that is missing, malformed or cannot be written.
McapExportReport write_episode_mcap(const std::string& dir, const std::string& path,
                                    const McapExportOptions& options = {});

}  // namespace garcia::view
