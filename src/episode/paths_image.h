// paths.png and frame sequences of an episode (Figure 27 style): the arena model seen from
// above with the grid, numbered targets and each robot's ground-truth path in its own colour,
// start and end markers and a legend. Built on render/ (OSMesa, no display).
#pragma once

#include <string>
#include <vector>

#include "maps/occupancy.h"
#include "episode/result.h"
#include "episode/scenario.h"
#include "episode/trajectory_csv.h"
#include "maps/grid.h"
#include "render/frame_sequence.h"
#include "render/path_scene.h"
#include "render/top_down_renderer.h"
#include "render/view_layout.h"

namespace garcia::episode {

// The overlay description: grid of `grid`, the cells `occupancy` blocks (hatched; null: none),
// the scenario's targets, one track per robot from `samples` (legend "r<i> <address>"), a
// title naming what ran (planner "auto" as chosen on `occupancy`), and the verdicts of
// `mission` (served times, cancels, failures: mission_marks.h; null: plain targets).
// write_paths_png() also lets each track move its body, and hatches the arena's blocked cells.
render::PathScene make_path_scene(const Scenario& s, const maps::GridSpec& grid,
                                  const std::vector<TrajectorySample>& samples,
                                  const maps::OccupancyMap* occupancy = nullptr,
                                  const MissionOut* mission = nullptr);

struct PathsImageOptions {
  int width = 0;           // 0: the scenario's outputs.image_width
  int height = 0;          // 0: the scenario's outputs.image_height
  std::string models_dir;  // empty: the default models directory
};

// Composes the scenario's scene (for the model), renders the final picture (with `mission`'s
// verdicts when given), writes `png_path`; returns what was drawn where.
render::RenderedFrame write_paths_png(const Scenario& s,
                                      const std::vector<TrajectorySample>& samples,
                                      const std::string& png_path, const PathsImageOptions& o = {},
                                      const MissionOut* mission = nullptr);

// Renders a frame sequence (PNG files, and an MP4 when opts.mp4 is set and ffmpeg exists);
// with `mission`, each frame shows the targets as they stood at its time.
render::FrameSequenceReport write_frames(const Scenario& s,
                                         const std::vector<TrajectorySample>& samples,
                                         const render::FrameSequenceOptions& frames,
                                         const PathsImageOptions& o = {},
                                         const MissionOut* mission = nullptr);

}  // namespace garcia::episode
