// Compass facings and headings, the one place for them: the grid protocol's eight facings (Dir,
// which net::Dir names), their row/column steps on the map grid, and their yaw angles. World
// frame as in maps/grid.h: yaw counter-clockwise from East, so North (row decreasing) = +pi/2.
#pragma once

#include <array>
#include <numbers>
#include <string>

namespace garcia::maps {

// Facing as the host types it (docs/protocol.md); kUnknown is "u". Clockwise from North.
enum class Dir { kN, kNE, kE, kSE, kS, kSW, kW, kNW, kUnknown };

inline constexpr int kCompassMoves = 8;  // N, NE, E, SE, S, SW, W, NW (Dir order)
// Row and column step of compass move k (0 = N ... 7 = NW): N is row - 1, E is col + 1.
inline constexpr std::array<int, kCompassMoves> kMoveDRow = {-1, -1, 0, 1, 1, 1, 0, -1};
inline constexpr std::array<int, kCompassMoves> kMoveDCol = {0, 1, 1, 1, 0, -1, -1, -1};

inline constexpr double kYawEast = 0.0;                     // heading E (col increasing)
inline constexpr double kYawNorth = std::numbers::pi / 2;   // heading N (row decreasing)
inline constexpr double kYawWest = std::numbers::pi;        // heading W (col decreasing)
inline constexpr double kYawSouth = -std::numbers::pi / 2;  // heading S (row increasing)

// Yaw in radians of a facing; kUnknown is taken as North, as the thesis's robots assume.
double dir_to_yaw(Dir dir);
// The compass facing (of the eight) nearest to a yaw in radians.
Dir yaw_to_dir(double yaw);
// Angle wrapped into (-pi, pi].
double wrap_angle(double radians);
// Heading for a compass letter N, E, S, W, NE, NW, SE, SW (upper case); false if unknown.
bool yaw_of_direction(const std::string& dir, double* yaw);

}  // namespace garcia::maps
