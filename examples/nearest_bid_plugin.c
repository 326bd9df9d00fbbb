/* An example distributed (round) allocator plugin in C: "bid on the nearest free target".
 * Every robot keeps the same replicated state (which targets are taken, who holds what) and
 * updates it from each round's bids, so all robots reach the same answer with no coordinator.
 *  - Round k: a robot without a target bids {its nearest free target, its cost to it}; a robot
 *    holding one (or finding none free) sends {-1, 0}.
 *  - Every bid-on target goes to its lowest bid (ties: the lower row).
 *  - Done when every robot holds a target or no target is free: at most min(robots, targets)
 *    rounds, since each round with bids assigns at least one target.
 * Build it as a shared library exporting garcia_round_plugin_entry() (CMakeLists.txt here, and
 * docs/allocators.md), then e.g.
 *   arena run --allocator-plugin ./nearest_bid_allocator.so
 * Parameters: none (any key is refused). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "alloc/round_plugin_api.h"

typedef struct instance {
  int robots, self, targets;
  double* costs; /* own row */
  int* holder;   /* per target: the row holding it, or -1 */
  int* holds;    /* per row: the target held, or -1 */
} instance;

static void* create(const char* const* keys, const char* const* values, int nparams, char* err,
                    size_t err_size) {
  if (nparams > 0) {
    snprintf(err, err_size, "unknown parameter %s=%s (this plugin takes none)", keys[0], values[0]);
    return NULL;
  }
  instance* in = calloc(1, sizeof *in);
  if (in == NULL) snprintf(err, err_size, "out of memory");
  return in;
}

static void release(instance* in) {
  free(in->costs);
  free(in->holder);
  free(in->holds);
  in->costs = NULL;
  in->holder = in->holds = NULL;
}

static void destroy(void* p) {
  release(p);
  free(p);
}

/* This robot's bid from the shared state. */
static void own_bid(const instance* in, double* out) {
  int best = -1;
  if (in->holds[in->self] < 0) {
    for (int j = 0; j < in->targets; ++j) {
      if (in->holder[j] >= 0) continue;
      if (best < 0 || in->costs[j] < in->costs[best]) best = j;
    }
  }
  out[0] = best;
  out[1] = best < 0 ? 0.0 : in->costs[best];
}

static int begin(void* p, int robots, int self_row, const double* own_costs, int targets,
                 double* out, int* out_len, char* err, size_t err_size) {
  instance* in = p;
  release(in);
  in->robots = robots;
  in->self = self_row;
  in->targets = targets;
  in->costs = malloc(sizeof(double) * (size_t)(targets > 0 ? targets : 1));
  in->holder = malloc(sizeof(int) * (size_t)(targets > 0 ? targets : 1));
  in->holds = malloc(sizeof(int) * (size_t)robots);
  if (!in->costs || !in->holder || !in->holds) {
    snprintf(err, err_size, "out of memory");
    return 1;
  }
  for (int j = 0; j < targets; ++j) {
    in->costs[j] = own_costs[j];
    in->holder[j] = -1;
  }
  for (int i = 0; i < robots; ++i) in->holds[i] = -1;
  own_bid(in, out);
  *out_len = 2;
  return 0;
}

static int advance(void* p, int round, const double* received, int robots, int len,
                   garcia_round_step* step, char* err, size_t err_size) {
  instance* in = p;
  (void)round;
  if (robots != in->robots || len != 2) {
    snprintf(err, err_size, "expected %d bids of 2 values", in->robots);
    return 1;
  }
  /* The winner of every target bid on this round: lowest amount, then lowest row. */
  for (int j = 0; j < in->targets; ++j) {
    int winner = -1;
    for (int r = 0; r < robots; ++r) {
      const double t = received[2 * r], amount = received[2 * r + 1];
      if (t != j || in->holds[r] >= 0 || in->holder[j] >= 0) continue;
      if (winner < 0 || amount < received[2 * winner + 1]) winner = r;
    }
    if (winner >= 0) {
      in->holder[j] = winner;
      in->holds[winner] = j;
    }
  }
  int unassigned = 0, free_targets = 0;
  for (int r = 0; r < robots; ++r) unassigned += in->holds[r] < 0;
  for (int j = 0; j < in->targets; ++j) free_targets += in->holder[j] < 0;
  step->outgoing_len = 2;
  if (unassigned == 0 || free_targets == 0) {
    step->done = 1;
    step->converged = 1;
    for (int r = 0; r < robots; ++r) step->assignment[r] = in->holds[r];
    step->own_target = in->holds[in->self];
    step->outgoing[0] = -1;
    step->outgoing[1] = 0;
    return 0;
  }
  own_bid(in, step->outgoing);
  return 0;
}

static const garcia_round_plugin kPlugin = {
    GARCIA_ROUND_PLUGIN_ABI,
    "nearest-bid",
    "example round plugin: robots bid on their nearest free target, lowest cost wins (BID)",
    GARCIA_WIRE_BID,
    create,
    destroy,
    begin,
    advance};

const garcia_round_plugin* garcia_round_plugin_entry(void) {
  return &kPlugin;
}
