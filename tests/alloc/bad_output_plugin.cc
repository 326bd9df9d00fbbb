// Plugins that break the solve() contract of plugin_api.h in one way each, chosen at build time
// by BAD_OUTPUT_MODE: the loader must refuse their output (crash: survive it), or (duplicates)
// pass it through.
#include "alloc/plugin_api.h"

#ifndef BAD_OUTPUT_MODE
#error "define BAD_OUTPUT_MODE"
#endif

namespace {
enum Mode {
  kOutOfRange = 1,
  kBelowMinusOne,
  kUnwritten,
  kOverrun,
  kDuplicates,
  kNullSolve,
  kNullDescriptor,
  kCrash
};

int solve(const double*, int rows, int cols, const char* const*, const char* const*, int,
          int* assignment, char*, size_t) {
  const int mode = BAD_OUTPUT_MODE;
  if (mode == kCrash) {
    volatile int* volatile p = nullptr;
    *p = 1;  // a NULL dereference: SIGSEGV
  }
  for (int i = 0; i < rows; ++i) {
    if (mode == kUnwritten && i == rows - 1) break;  // the last robot's entry is never written
    assignment[i] = i < cols ? i : -1;
  }
  if (mode == kOutOfRange) assignment[0] = cols;  // one past the last target
  if (mode == kBelowMinusOne) assignment[rows - 1] = -2;
  if (mode == kOverrun) assignment[rows] = 0;  // one entry too many
  if (mode == kDuplicates)
    for (int i = 0; i < rows; ++i) assignment[i] = 0;  // everyone on target 0
  return 0;
}

const garcia_alloc_plugin kPlugin = {GARCIA_ALLOC_PLUGIN_ABI, "bad-output", "test",
                                     BAD_OUTPUT_MODE == kNullSolve ? nullptr : solve};
}  // namespace

extern "C" const garcia_alloc_plugin* garcia_alloc_plugin_entry(void) {
  return BAD_OUTPUT_MODE == kNullDescriptor ? nullptr : &kPlugin;
}
