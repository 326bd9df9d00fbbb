// The occupancy map of an arena (maps/occupancy.h) from its compiled MuJoCo model:
// which cells a robot may stand and pivot on, and which moves between neighbouring cells it may
// drive, tested with MuJoCo's collision functions through ObstacleProbe (docs/motion.md,
// "Occupancy"). Computed once per episode, before anything runs.
#pragma once

#include "maps/occupancy.h"
#include "physics/scene_builder.h"

namespace garcia {

struct OccupancyOptions {
  double margin_m = 0.03;          // clearance kept between the chassis and any obstacle
  double heading_step_deg = 15.0;  // headings tested at a cell centre (the robot pivots there)
  double sweep_step_m = 0.02;      // spacing of the poses tested along a move
  double floor_probe_m = 0.05;     // ground must lie within this below the grid's surface
};

// The map of `scene`'s grid, probed with robot `robot`'s chassis (the scene's robots are all
// Garcias, any one will do). A cell is blocked when the chassis at its centre, at any tested
// heading, comes within margin_m of an obstacle geom (why: the geoms' labels, ", "-separated),
// or when no ground lies under its centre (why: "no floor"). A move is blocked when it leaves
// the map, either end cell is blocked, or the chassis driven along the segment between the two
// centres, facing the move's direction, comes within margin_m of an obstacle. Throws
// std::invalid_argument for a scene without that robot or options out of range.
maps::OccupancyMap build_occupancy(const Scene& scene, int robot = 0,
                                     const OccupancyOptions& options = {});

}  // namespace garcia
