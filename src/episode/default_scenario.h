// The built-in scenario `arena run` uses without an argument, and random placement of robots and
// targets for the --robots/--targets overrides.
#pragma once

#include <cstdint>

#include "episode/scenario.h"

namespace garcia::episode {

// The thesis's Figure 24 setup: the 10x8 map, 3 robots on the bottom row facing North, 4 targets,
// column-decided, thesis-grid, lockstep. The figure's cells are not in the text; these cells are
// chosen so that the faithful column-decided listing needs eight iterations, as in the figure,
// and so that the thesis-grid paths of the resulting assignment do not cross.
Scenario default_scenario();

// Replace the robots with `count` robots at distinct random cells of `grid`, facing North,
// avoiding target cells; draws come from the scenario seed. Throws if the map is too small.
void place_random_robots(Scenario* s, const GridSpec& grid, int count);
// Replace the targets with `count` targets at distinct random cells not occupied by a robot.
void place_random_targets(Scenario* s, const GridSpec& grid, int count);

}  // namespace garcia::episode
