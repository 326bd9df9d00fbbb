// A sweep: the cartesian product allocators x replan policies x planners x arenas x robot counts
// x target counts x seeds x loss rates x radio ranges over a base scenario (schemas/sweep.schema.json). Each point becomes one
// episode scenario with its own UDP/TCP ports and its own loopback address block, so parallel
// episodes never hear each other (UDP broadcast on loopback reaches every socket bound to the
// port).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "episode/catalog.h"
#include "episode/scenario.h"
#include "episode/slurm_options.h"

namespace garcia::episode {

struct SweepSpec {
  Scenario base;                        // the scenario every episode starts from
  std::vector<std::string> allocators;  // empty: the base's allocator only
  // User allocators: each plugin's allocator joins the allocators axis under its own name.
  std::vector<std::string> allocator_plugins;  // shared libraries (absolute once parsed)
  std::vector<std::string> replans;            // mission.replan policies; empty: the base's only
  std::vector<std::string> planners;           // planner names; empty: the base's planner only
  std::vector<std::string> arenas;             // arena names; empty: the base's arena only
  std::vector<int> robots;           // robot counts (random free cells); empty: base robots
  std::vector<int> targets;          // target counts (random free cells); empty: base targets
  bool targets_as_robots = false;    // "targets": "robots": as many targets as robots
  std::vector<std::uint64_t> seeds;  // empty: the base's seed only
  std::vector<double> loss;          // loss rates; empty: the base's loss only
  std::vector<double> radio_ranges;  // radio.range_m values (m); empty: the base's radio only
  std::string out = "sweep-out";     // output directory, one sub-directory per episode
                                     // (once parsed: relative to the spec's directory)
  int jobs = 0;                      // parallel processes; 0 = number of cores
  int base_port = 30000;             // episode k uses UDP base+2k and TCP base+2k+1
  SlurmOptions slurm;                // the job array's options (`--backend slurm` only)
};

// One point of the product, ready to run.
struct SweepEpisode {
  int index = 0;          // 0-based, in product order
  std::string id;         // directory name: "0003-column-decided-r3-t4-s1-l0.1", with
                          // "-astar-obstacles" after the allocator when those axes are given
  std::string allocator;  // axis values of this point ("name+vfc": with radio.vfc on)
  std::string replan;     // mission.replan as a name ("none", "on-idle", ...)
  std::string planner;    // the planner the scenario names ("auto" resolves per arena)
  std::string arena;
  int robots = 0;
  int targets = 0;
  std::uint64_t seed = 0;
  double loss = 0;
  double radio_range = 0;  // radio.range_m (0: the spec has no radio_ranges axis)
  Scenario scenario;  // the full scenario (outputs.dir = <out>/<id>)
};

// Parse a sweep spec. Every relative path in it (base, an inline base's allocator.plugin,
// allocator_plugins, out) is relative to `spec_dir`, the spec file's directory; plugin paths
// come back absolute (an episode runs from its own scenario.json). Throws
// std::invalid_argument naming the field.
SweepSpec parse_sweep_spec(const nlohmann::json& j, const std::string& spec_dir);
SweepSpec load_sweep_spec_file(const std::string& path);  // read and parse a file

// Expand into episodes (product order: allocator, replan, planner, arena, robots, targets, seed,
// loss, radio range; the last varies fastest; the id names replan, planner and arena only when the spec lists
// them); every
// point is checked against `catalog`. Throws if a point cannot be built (an unknown allocator, too
// many robots for the map, ports run out).
std::vector<SweepEpisode> expand_sweep(const SweepSpec& spec, const Catalog& catalog);

}  // namespace garcia::episode
