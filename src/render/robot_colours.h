// Robot colours that stay apart where it matters: small teams keep palette_color(i); a larger
// team gets colours from a pool of golden-angle hues at alternating lightness, each robot the
// unused one farthest (CIE76) from the colours of robots it could be mistaken for: the robots
// next to it in the legend and those whose start or end markers lie near its own.
#pragma once

#include <vector>

#include "render/image.h"
#include "render/path_scene.h"

namespace garcia::render {

inline constexpr std::size_t kPaletteTeam = 12;   // teams up to this size keep palette_color(i)
inline constexpr double kNeighbourSquares = 4.5;  // "near": within this many grid squares

// CIE76 colour difference: Euclidean distance of the two sRGB colours in CIELAB (D65).
double delta_e76(Rgb8 a, Rgb8 b);

// Each robot's neighbours for colouring (both ways): the next and previous index, and robots
// with a start or end point within kNeighbourSquares grid squares of its start or end.
std::vector<std::vector<int>> colour_neighbours(const PathScene& scene);

// The colour of each robot: its track's color when set; else palette_color(i) for a team of
// up to kPaletteTeam robots; else the assignment described above (deterministic).
std::vector<Rgb8> robot_colours(const PathScene& scene);

}  // namespace garcia::render
