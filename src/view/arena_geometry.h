// What the replay page and the MCAP scene draw of an arena: its grid, the cells robots cannot
// stand on (the occupancy map) and every static collision geom (walls, boxes, pillars) seen
// from above, read from the compiled MuJoCo scene of the episode's scenario.
#pragma once

#include <string>
#include <vector>

#include "episode/scenario.h"
#include "maps/grid.h"

namespace garcia::view {

// One static geom, projected onto the floor plane.
struct FloorShape {
  std::string name;   // MJCF geom name ("" if unnamed)
  std::string shape;  // "box" (hx, hy) or "circle" (r)
  double x = 0, y = 0, z = 0;  // world centre, metres
  double yaw = 0;              // rotation about z, radians (boxes)
  double hx = 0, hy = 0, hz = 0;  // box half sizes, metres (hz: half height, for 3-D viewers)
  double r = 0;                   // circle radius, metres
  float rgba[4] = {0.5f, 0.5f, 0.5f, 1.0f};  // the geom's colour (its material's if it has one)
};

struct ArenaGeometry {
  maps::GridSpec grid;               // the arena's grid
  std::vector<Cell> blocked;         // cells a robot cannot stand on, row-major order
  std::vector<FloorShape> shapes;    // static collision geoms, model order
};

// The geometry of `s`'s arena under `models_dir` ("" = the default models directory). Throws
// what building the scene throws for an unknown or broken arena.
ArenaGeometry arena_geometry(const episode::Scenario& s, const std::string& models_dir);

}  // namespace garcia::view
