// The lockstep watchdog of every test that asserts it never fired (watchdog_fires == 0): 20 s
// of wall time instead of the run's default 2 s. The watchdog forces a tick when a participant
// has not parked for that long; on a loaded machine (a build beside the suite, sanitizers) a
// thread can be descheduled for seconds, so 2 s would fail a correct run. 20 s is far beyond any
// such stall and still ends a really stuck test well within its ctest timeout.
#pragma once

#include <chrono>

namespace garcia {

inline constexpr std::chrono::milliseconds kTestWatchdog{20000};  // for LockstepGate::Options

}  // namespace garcia
