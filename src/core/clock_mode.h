// How simulated time relates to wall time: the one clock enum of the project (the gate, the
// scenario, the CLI). docs/architecture.md, "Time".
#pragma once

namespace garcia {

enum class ClockMode {
  kLockstep,  // as fast as the CPU allows, reproducible: a tick waits for every participant
  kRealtime,  // paced at rtf times the wall clock (needed with endpoints outside the process)
};

}  // namespace garcia
