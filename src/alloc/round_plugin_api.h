/* The C entry point of a distributed (round) allocator plugin, beside plugin_api.h's
 * centralized one; each has its own ABI version (both 1 today). A library may export either entry point or both (then with the same name).
 *     const garcia_round_plugin* garcia_round_plugin_entry(void);
 * returns a pointer to a static descriptor whose abi_version is GARCIA_ROUND_PLUGIN_ABI.
 * One instance runs per robot. The robots play synchronous rounds: in round k every robot
 * publishes a vector of doubles; once a robot holds every robot's round-k vector (in row
 * order, its own included, as received off the wire) advance() gives the round-k+1 vector,
 * until it says done. Every robot that sees the same vectors must reach the same answer.
 * The vector's length is fixed by the wire format: GARCIA_WIRE_XPREF, one value per target
 * (sent as floats with 6 significant digits); GARCIA_WIRE_BID, two: {target or -1, amount}
 * (target an integer, -1..max(robots, targets)-1; amount exact).
 * Every function returns 0 on success; otherwise non-zero with a message in err (err_size
 * bytes, NUL-terminated). The host checks everything written (docs/allocators.md) and turns
 * any violation into that robot's recorded failure. See examples/nearest_bid_plugin.c. */
#ifndef GARCIA_ROUND_PLUGIN_API_H
#define GARCIA_ROUND_PLUGIN_API_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GARCIA_ROUND_PLUGIN_ABI 1u                            /* bump on any layout change */
#define GARCIA_ROUND_PLUGIN_ENTRY "garcia_round_plugin_entry" /* the symbol looked up */

#define GARCIA_WIRE_XPREF 0 /* vector = one value per target */
#define GARCIA_WIRE_BID 1   /* vector = {target or -1, amount} */

/* What advance() reports, written by the plugin into a struct the host provides. */
typedef struct garcia_round_step {
  int done;         /* non-zero: this robot has its final answer */
  int converged;    /* when done: 0 if it stopped at an iteration limit */
  int own_target;   /* when done: this robot's target (-1: none); = assignment[self_row] */
  int outgoing_len; /* length written to outgoing: must be the wire format's length */
  double* outgoing; /* host buffer (room for that length): the next round's vector; when
                       done, the vector to keep answering with for later rounds */
  int* assignment;  /* host buffer of `robots` entries: when done, every robot's target or -1 */
} garcia_round_step;

typedef struct garcia_round_plugin {
  uint32_t abi_version;    /* must equal GARCIA_ROUND_PLUGIN_ABI */
  const char* name;        /* registry name: letters, digits, '-' and '_' only */
  const char* description; /* one line for `arena list` */
  int wire;                /* GARCIA_WIRE_XPREF or GARCIA_WIRE_BID */
  /* Makes one robot's instance from the nparams key/value strings (--param key=value); reject
   * unknown keys. Returns NULL (with a message in err) on error. */
  void* (*create)(const char* const* param_keys, const char* const* param_values, int nparams,
                  char* err, size_t err_size);
  /* Frees an instance made by create(). */
  void (*destroy)(void* instance);
  /* Starts a decision: `robots` rows, this robot is `self_row`, own_costs its `targets` costs.
   * Writes the round-0 vector to out (room for the wire format's length) and its length to
   * *out_len. */
  int (*begin)(void* instance, int robots, int self_row, const double* own_costs, int targets,
               double* out, int* out_len, char* err, size_t err_size);
  /* Round `round`: received is robots x len, row-major (row r = robot r's vector). Fills step.
   */
  int (*advance)(void* instance, int round, const double* received, int robots, int len,
                 garcia_round_step* step, char* err, size_t err_size);
} garcia_round_plugin;

/* The type of the entry point. */
typedef const garcia_round_plugin* (*garcia_round_plugin_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* GARCIA_ROUND_PLUGIN_API_H */
