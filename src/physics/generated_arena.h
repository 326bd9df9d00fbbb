// Arenas made from their name instead of a file: "open-<R>x<C>" is an open field of R rows and
// C columns of 0.5 m cells with walls around it and nothing inside (like models/arenas/
// open-40x40.xml), so a large team needs no hand-written arena. A file of the same name under
// models/arenas/ takes precedence.
#pragma once

#include <optional>
#include <string>

#include "maps/grid.h"

namespace garcia {

// Size of a generated arena.
struct GeneratedArenaSize {
  int rows = 0;  // R of open-RxC
  int cols = 0;  // C of open-RxC
};

inline constexpr int kMaxGeneratedSide = 100;  // the protocol's MAP limit (MAX_ROWS_COLS)
inline constexpr const char* kGeneratedArenaPattern = "open-RxC";  // for help and errors

// The size named by "open-<R>x<C>"; nullopt for any other name. Throws std::invalid_argument
// for a name of that form with R or C outside 1..kMaxGeneratedSide.
std::optional<GeneratedArenaSize> generated_arena_size(const std::string& name);

// The grid of the arena: 0.5 m cells, centred on the world origin, surface at z = 0.
maps::GridSpec generated_arena_grid(const GeneratedArenaSize& size);

// The MJCF text of the arena (garcia_grid, floor, four walls), as generated_arena_grid() lays it
// out.
std::string generated_arena_xml(const GeneratedArenaSize& size);

}  // namespace garcia
