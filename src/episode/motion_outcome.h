// Whether each robot of a finished episode reached its target, and if not why: the per-robot
// motion fields of result.json (reached, stopped_by, min_robot_distance_m) and the reason of a
// not_reached outcome. Ground truth only: the robots' own view (odometry) is not consulted.
#pragma once

#include <string>
#include <vector>

#include "episode/result.h"
#include "episode/trajectory_csv.h"

namespace garcia::episode {

// Fills robots[].reached / stopped_by / min_robot_distance_m and res->reached / with_target,
// and clears arrival_s of a robot that did not reach (its idle time is no arrival). Needs
// robots[].target_cell, distance_to_target_m and behaviours, and the scenario's reach radius.
void fill_motion_outcomes(EpisodeResult* res, const std::vector<TrajectorySample>& trajectory);

// "robot 1 (127.0.0.11): target 2 at (5, 4) not reached, 0.94 m from its centre: STALL at
// 12.3 s, blocked by r0; ..." for every robot with a target that did not reach it; "" if none.
std::string describe_not_reached(const EpisodeResult& res);

}  // namespace garcia::episode
