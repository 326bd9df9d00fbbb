#include "episode/default_scenario.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/rng.h"

namespace garcia::episode {

Scenario default_scenario() {
  Scenario s;
  s.name = "thesis-figure-24";
  s.robots = {{{9, 1}, "N"}, {{9, 4}, "N"}, {{9, 6}, "N"}};
  s.targets = {{1, 2}, {3, 7}, {5, 4}, {6, 1}};
  return s;
}

namespace {

// Distinct random cells of the map not in `taken`, drawn from `rng`.
std::vector<Cell> random_free_cells(const maps::GridSpec& a, const std::vector<Cell>& taken, int count,
                                    const CellFilter& usable, Rng* rng, const char* field) {
  std::vector<Cell> free;
  for (int r = 0; r < a.rows; ++r) {
    for (int c = 0; c < a.cols; ++c) {
      const Cell cell{r, c};
      if (usable && !usable(cell)) continue;
      if (std::find(taken.begin(), taken.end(), cell) == taken.end()) free.push_back(cell);
    }
  }
  if (count < 1 || static_cast<std::size_t>(count) > free.size()) {
    throw std::invalid_argument(std::string(field) + ": cannot place " + std::to_string(count) +
                                " on the " + std::to_string(a.rows) + "x" + std::to_string(a.cols) +
                                " map with " + std::to_string(free.size()) +
                                " free cells (need 1.." + std::to_string(free.size()) + ")");
  }
  // Partial Fisher-Yates with the run's own stream.
  for (int i = 0; i < count; ++i) {
    const auto k =
        static_cast<std::size_t>(rng->uniform_int(i, static_cast<std::int64_t>(free.size()) - 1));
    std::swap(free[static_cast<std::size_t>(i)], free[k]);
  }
  free.resize(static_cast<std::size_t>(count));
  return free;
}

constexpr std::uint64_t kRobotPlacementTag = 0x726f626f74ULL;     // "robot"
constexpr std::uint64_t kTargetPlacementTag = 0x746172676574ULL;  // "target"

}  // namespace

void place_random_robots(Scenario* s, const maps::GridSpec& grid, int count, const CellFilter& usable) {
  Rng rng = Rng(s->seed).fork(kRobotPlacementTag);
  const auto cells = random_free_cells(grid, s->targets, count, usable, &rng, "--robots");
  s->robots.clear();
  for (const Cell& c : cells) s->robots.push_back({c, "N"});
}

void place_random_targets(Scenario* s, const maps::GridSpec& grid, int count, const CellFilter& usable) {
  Rng rng = Rng(s->seed).fork(kTargetPlacementTag);
  std::vector<Cell> taken;
  for (const auto& r : s->robots) taken.push_back(r.cell);
  s->targets = random_free_cells(grid, taken, count, usable, &rng, "--targets");
  s->timing.clear();  // new cells: every one known at the start and served on arrival
}

}  // namespace garcia::episode
