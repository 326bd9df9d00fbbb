// garcia-plugin-worker: a small program that is only a plugin worker. The host execs it instead
// of itself when it sits beside the running program (build/arena, build/garcia-plugin-worker),
// because it starts in a few milliseconds where the whole arena binary takes ~0.1 s of
// relocation. The work happens in plugin_process.cc's hook before main().
#include <cstdio>

#include "alloc/plugin_process.h"

int main() {
  garcia::alloc::serve_as_plugin_worker_if_asked();  // returns only if not started by a host
  std::fprintf(stderr,
               "garcia-plugin-worker: started by arena to run allocator plugins; "
               "not for direct use\n");
  return 2;
}
