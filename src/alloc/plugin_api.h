/* The C entry point of a centralized allocator plugin (a shared library loaded with
 * --allocator-plugin); the distributed one is round_plugin_api.h, and a library may export
 * both. A centralized plugin defines
 *     const garcia_alloc_plugin* garcia_alloc_plugin_entry(void);
 * returning a pointer to a static descriptor whose abi_version is GARCIA_ALLOC_PLUGIN_ABI.
 * The descriptor and the strings it points to must stay valid while the library is loaded.
 * Its code runs in a worker process (one per allocator instance), never in the episode's.
 * See docs/allocators.md and examples/nearest_first_plugin.cc. Plain C, so that a plugin can
 * be written in C, C++ or anything that exports C symbols. */
#ifndef GARCIA_ALLOC_PLUGIN_API_H
#define GARCIA_ALLOC_PLUGIN_API_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GARCIA_ALLOC_PLUGIN_ABI 1u                            /* bump on any layout change */
#define GARCIA_ALLOC_PLUGIN_ENTRY "garcia_alloc_plugin_entry" /* the symbol looked up */

/* A centralized allocator: every robot runs it on the full matrix. */
typedef struct garcia_alloc_plugin {
  uint32_t abi_version;    /* must equal GARCIA_ALLOC_PLUGIN_ABI */
  const char* name;        /* registry name: letters, digits, '-' and '_' only */
  const char* description; /* one line for `arena list` */
  /* Solves one problem. costs: rows x cols, row-major (row = robot). params: nparams
   * key/value strings (--param key=value). Writes exactly rows entries (target index
   * 0..cols-1, or -1 for none) to assignment. Returns 0 on success; otherwise non-zero with a
   * message in err (err_size bytes, NUL-terminated), e.g. for an unknown parameter. The
   * host refuses (std::runtime_error naming the plugin) a result with an entry left
   * unwritten, a target out of range, or a write past the rows entries; a crash or a call
   * past plugin_timeout_s likewise. */
  int (*solve)(const double* costs, int rows, int cols, const char* const* param_keys,
               const char* const* param_values, int nparams, int* assignment, char* err,
               size_t err_size);
} garcia_alloc_plugin;

/* The type of the entry point. */
typedef const garcia_alloc_plugin* (*garcia_alloc_plugin_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* GARCIA_ALLOC_PLUGIN_API_H */
