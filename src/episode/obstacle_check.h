// The arena's obstacles against a scenario's cells. A robot may not start in a cell where its
// chassis, at the cell centre facing its start heading, overlaps an obstacle (it would start
// inside it); a target may not lie in a cell where the chassis overlaps an obstacle facing each
// of N, E, S and W (no robot could stand there). Geometry: physics/obstacle_probe.h.
#pragma once

#include <string>
#include <vector>

#include "episode/scenario.h"

namespace garcia::episode {

// Obstacles (by label) covering `cell` for a robot standing there facing `facing` (a compass
// letter); empty when none. The arena is compiled once per process and arena.
std::vector<std::string> start_covered_by(const std::string& arena, const std::string& models_dir,
                                          Cell cell, const std::string& facing);
// Obstacles covering `cell` as a target: those the chassis overlaps facing N, when it overlaps
// one facing each of N, E, S and W; else empty.
std::vector<std::string> target_covered_by(const std::string& arena, const std::string& models_dir,
                                           Cell cell);

// Throws std::invalid_argument naming the field, the cell and the obstacle, e.g.
// "scenario: targets[2]: cell (1, 4) is covered by obstacle 'inner_wall' of arena obstacles".
void check_obstacles(const Scenario& s, const std::string& models_dir);

}  // namespace garcia::episode
