// The built-in scenario `arena run` uses without an argument, and random placement of robots and
// targets for the --robots/--targets overrides.
#pragma once

#include <cstdint>
#include <functional>

#include "episode/scenario.h"

namespace garcia::episode {

// The thesis's Figure 24 setup: the 10x8 map, 3 robots on the bottom row facing North, 4 targets,
// column-decided, thesis-grid, lockstep. The figure's cells are not in the text; these cells are
// chosen so that the faithful column-decided listing needs eight iterations, as in the figure,
// and so that the thesis-grid paths of the resulting assignment do not cross.
Scenario default_scenario();

// Which cells random placement may use (e.g. those no obstacle covers); empty: every cell.
using CellFilter = std::function<bool(Cell)>;

// Replace the robots with `count` robots at distinct random cells of `grid` that `usable`
// accepts, facing North, avoiding target cells; draws come from the scenario seed. Throws if
// the map has too few such cells.
void place_random_robots(Scenario* s, const maps::GridSpec& grid, int count,
                         const CellFilter& usable = {});
// Replace the targets with `count` targets at distinct random cells that `usable` accepts and no
// robot occupies (their timing is dropped: each is known at the start).
void place_random_targets(Scenario* s, const maps::GridSpec& grid, int count,
                          const CellFilter& usable = {});

}  // namespace garcia::episode
