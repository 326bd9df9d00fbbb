// Round (distributed) plugins that break round_plugin_api.h in one way each, chosen at build time by
// BAD_ROUND_MODE; kGood is a correct one (everyone done in round 0, robot i on target i). The
// host must refuse every other one with a message naming the plugin, never fall over itself.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "alloc/round_plugin_api.h"

#ifndef BAD_ROUND_MODE
#error "define BAD_ROUND_MODE"
#endif

namespace {
enum Mode {
  kGood = 1,
  kWrongAbi,
  kNullDescriptor,
  kNullAdvance,
  kOutOfRange,
  kWrongLength,
  kNan,
  kCrash,
  kAbort,
  kHang,
  kBadBid,
  kReplacedPointer,
  kOwnMismatch,
  kOverrun,
  kRefuseParams,
  kBadWire,
  kCrashInEntry
};
constexpr int kMode = BAD_ROUND_MODE;

struct Instance {
  int robots = 0, self = 0, targets = 0;
};
Instance instances[64];  // one per worker is enough; no allocation needed
int used = 0;

void* create(const char* const* keys, const char* const*, int nparams, char* err, size_t n) {
  if (kMode == kRefuseParams || nparams > 0) {
    std::snprintf(err, n, "no parameters here (got %s)", nparams > 0 ? keys[0] : "none");
    return nullptr;
  }
  return &instances[used++ % 64];
}

void destroy(void*) {}

void crash() {
  volatile int* volatile p = nullptr;
  *p = 1;  // a NULL dereference: SIGSEGV
}

int begin(void* p, int robots, int self, const double* costs, int targets, double* out,
          int* out_len, char*, size_t) {
  auto* in = static_cast<Instance*>(p);
  *in = {robots, self, targets};
  const int len = kMode == kBadBid ? 2 : targets;
  for (int j = 0; j < len; ++j) out[j] = kMode == kBadBid ? j : costs[j];
  *out_len = len;
  if (kMode == kAbort) std::abort();
  return 0;
}

int advance(void* p, int, const double*, int robots, int len, garcia_round_step* s, char*, size_t) {
  const auto* in = static_cast<const Instance*>(p);
  if (kMode == kCrash) crash();
  if (kMode == kHang) {
    volatile int spin = 1;
    while (spin) {
    }
  }
  for (int j = 0; j < len; ++j) s->outgoing[j] = 0.5;
  s->outgoing_len = kMode == kWrongLength ? len + 1 : len;
  if (kMode == kNan) s->outgoing[len - 1] = std::nan("");
  if (kMode == kBadBid) s->outgoing[0] = 1.5;
  s->done = 1;
  s->converged = 1;
  for (int i = 0; i < robots; ++i) s->assignment[i] = i < in->targets ? i : -1;
  if (kMode == kOutOfRange) s->assignment[0] = in->targets;  // one past the last target
  if (kMode == kOverrun) s->assignment[robots] = 0;          // one entry too many
  s->own_target = s->assignment[in->self];
  if (kMode == kOwnMismatch) s->own_target = -1;
  if (kMode == kReplacedPointer) s->outgoing = nullptr;
  return 0;
}

const garcia_round_plugin kPlugin = {
    kMode == kWrongAbi ? GARCIA_ROUND_PLUGIN_ABI + 1 : GARCIA_ROUND_PLUGIN_ABI,
    "bad-round",
    "test",
    kMode == kBadBid    ? GARCIA_WIRE_BID
    : kMode == kBadWire ? 7
                        : GARCIA_WIRE_XPREF,
    create,
    destroy,
    begin,
    kMode == kNullAdvance ? nullptr : advance};
}  // namespace

extern "C" const garcia_round_plugin* garcia_round_plugin_entry(void) {
  if (kMode == kCrashInEntry) crash();
  return kMode == kNullDescriptor ? nullptr : &kPlugin;
}
