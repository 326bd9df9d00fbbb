// A plugin built for another ABI version: the loader must refuse it with a clear message.
#include "alloc/plugin_api.h"

namespace {
int solve(const double*, int, int, const char* const*, const char* const*, int, int*, char*,
          size_t) {
  return 0;
}
const garcia_alloc_plugin kPlugin = {GARCIA_ALLOC_PLUGIN_ABI + 1, "wrong-abi", "test", solve};
}  // namespace

extern "C" const garcia_alloc_plugin* garcia_alloc_plugin_entry(void) {
  return &kPlugin;
}
