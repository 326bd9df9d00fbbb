// The host's map as the thesis's showMap() prints it (Appendix A, Figure 16): a rows x cols
// grid with column numbers on top, row numbers on the left, targets as t<j> and robots as r<i>
// in their cells (a target wins a cell it shares with a robot, as the listing's map::insert).
#pragma once

#include <string>
#include <vector>

#include "net/message.h"

namespace garcia::agents {

// Text of the map, lines ending in '\n'. Robots or targets off the map (e.g. 9999) are not
// drawn. rows or cols < 1 gives the listing's "No valid map exists" message.
std::string draw_map(int rows, int cols, const std::vector<net::Cell>& robots,
                     const std::vector<net::Cell>& targets);

}  // namespace garcia::agents
