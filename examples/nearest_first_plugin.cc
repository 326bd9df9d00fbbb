// An example allocator plugin: robots, in row order, each take their nearest free target.
// Build it as a shared library exporting garcia_alloc_plugin_entry() (see CMakeLists.txt here
// and docs/allocators.md), then run e.g.
//   arena allocate --allocator-plugin ./nearest_first_allocator.so --allocator nearest-first
//     --costs costs.csv --param reverse=1
// Parameters: reverse=0|1 (1: the last robot chooses first).
#include <cstdio>
#include <cstring>

#include "alloc/plugin_api.h"

namespace {

int solve(const double* costs, int rows, int cols, const char* const* keys,
          const char* const* values, int nparams, int* assignment, char* err, size_t err_size) {
  bool reverse = false;
  for (int p = 0; p < nparams; ++p) {
    if (std::strcmp(keys[p], "reverse") == 0 &&
        (std::strcmp(values[p], "0") == 0 || std::strcmp(values[p], "1") == 0)) {
      reverse = values[p][0] == '1';
    } else {
      std::snprintf(err, err_size, "unknown parameter %s=%s (known: reverse=0|1)", keys[p],
                    values[p]);
      return 1;
    }
  }
  for (int i = 0; i < rows; ++i) assignment[i] = -1;
  // At most 4096 targets here, to keep the example free of allocation.
  static constexpr int kMaxTargets = 4096;
  if (cols > kMaxTargets) {
    std::snprintf(err, err_size, "at most %d targets", kMaxTargets);
    return 2;
  }
  bool taken[kMaxTargets] = {};
  for (int k = 0; k < rows; ++k) {
    const int i = reverse ? rows - 1 - k : k;
    int best = -1;
    for (int j = 0; j < cols; ++j) {
      if (taken[j]) continue;
      if (best < 0 || costs[i * cols + j] < costs[i * cols + best]) best = j;
    }
    if (best < 0) break;  // every target taken
    taken[best] = true;
    assignment[i] = best;
  }
  return 0;
}

const garcia_alloc_plugin kPlugin = {
    GARCIA_ALLOC_PLUGIN_ABI, "nearest-first",
    "example plugin: robots in row order take their nearest free target", solve};

}  // namespace

extern "C" const garcia_alloc_plugin* garcia_alloc_plugin_entry(void) {
  return &kPlugin;
}
