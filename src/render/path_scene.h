// What a top-down path picture shows: the grid, the targets and each robot's trajectory.
// World frame: x East, y North (metres). The grid is maps/grid.h's maps::GridSpec (a plain
// struct): row 0 is the North edge, rows grow South, columns grow East, (origin_x, origin_y)
// is the North-West corner of cell (0, 0) and surface_z the height the cells lie on.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "maps/grid.h"
#include "render/image.h"

namespace garcia::render {

using ::garcia::maps::GridSpec;  // the arena grid (maps/grid.h, header only)

struct PoseSample {
  double t = 0.0;    // simulated time, seconds (non-decreasing along a trajectory)
  double x = 0.0;    // metres, East
  double y = 0.0;    // metres, North
  double yaw = 0.0;  // radians, counter-clockwise from East
};

// A span a robot was switched off (a mission's fail event): a cross marks where it stopped.
struct Failure {
  double at_s = 0.0;                                             // simulated time it failed
  double recovered_s = std::numeric_limits<double>::infinity();  // switched on again (inf: never)
};

struct RobotTrack {
  std::string name;                 // legend text, e.g. "garcia0 (10.0.0.1)"
  std::vector<PoseSample> samples;  // the path; may be empty (legend entry only)
  std::optional<Rgb8> color;        // path colour; unset: robot_colours.h picks one
  std::string body;                 // optional model body with a free joint to place at the
                                    // track's pose (empty: the body is drawn where mjData has it)
  std::vector<Failure> failures;    // by time; each draws a cross (X) in its colour at its pose
                                    // then, and a path that ends failed ends in the cross
};

struct TargetMark {
  int row = 0;        // grid row of the target cell
  int col = 0;        // grid column of the target cell
  std::string label;  // text drawn beside it; empty: its index in PathScene::targets
  // A mission's ground truth (target_marks.h draws it); the defaults draw a plain ring.
  double appear_s = 0.0;                // drawn only from this time on
  bool judged = false;                  // served_s/cancelled_s are known: else "open"
  std::optional<double> served_s{};     // served then: solid ring, server's colour, the time
  int served_by = -1;                   // index in PathScene::robots of the robot that served it
  std::optional<double> cancelled_s{};  // cancelled then: grey ring struck through
};

// A cell of the grid drawn hatched: one a robot cannot stand on (the occupancy map's).
struct BlockedCell {
  int row = 0;  // grid row
  int col = 0;  // grid column
};

struct PathScene {
  maps::GridSpec grid;                     // the arena grid
  std::vector<BlockedCell> blocked;  // drawn hatched over the floor, under everything else
  std::vector<TargetMark> targets;   // marked and numbered
  std::vector<RobotTrack> robots;    // one path, colour and legend entry each
  std::string title;                 // optional caption drawn above the map
  bool show_clock = false;           // also draw "t = 12.3 s" (the time drawn up to) at the
                                     // right end of the title strip (frame sequences)
};

// Throws std::invalid_argument naming the field when the scene cannot be drawn (grid without
// cells or with a non-positive square, a target outside the grid, non-finite samples, time
// going backwards, a blocked cell outside the grid, a target time that is not finite, a served_by
// that is no robot, failures out of order or recovering before they fail).
void validate_scene(const PathScene& scene);

// The samples of a track up to time `until`, ending with the pose interpolated at `until`
// (position linearly, yaw along the shorter arc). Empty when the track starts after `until`.
std::vector<PoseSample> track_until(const RobotTrack& track, double until);

// The colour robot i of a small team (robot_colours.h) gets when its track sets none: 10
// well-separated colours, then hues spread by the golden angle. None is close to the
// renderer's grid, target or text colours.
Rgb8 palette_color(int i);

}  // namespace garcia::render
