// The options of a test episode: a watchdog a loaded machine cannot trip. Apart from
// test_support.h so the tests that only exec the binary need not link the episode library.
#pragma once

#include "../test_watchdog.h"  // kTestWatchdog
#include "episode/episode.h"   // EpisodeOptions

namespace garcia::episode::testing {

// The options every test episode runs with: the load-immune watchdog (test_watchdog.h), so a
// test asserting watchdog_fires == 0 cannot be failed by a busy machine; the rest default.
inline EpisodeOptions test_options() {
  EpisodeOptions o;
  o.watchdog = kTestWatchdog;
  return o;
}

}  // namespace garcia::episode::testing
