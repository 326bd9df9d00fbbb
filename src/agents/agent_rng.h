// The random stream of robot `index` in a run with `seed`: beacon intervals and tie-breaks.
// One derivation for every place a robot is made (an episode's in-process robots, the
// standalone `arena agent --seed S --index I`), so the same seed and index give the same
// robot wherever it runs.
#pragma once

#include <cstdint>

#include "core/rng.h"

namespace garcia::agents {

inline constexpr std::uint64_t kAgentRngTag = 0x6167656e74ULL;  // "agent"

inline Rng agent_rng(std::uint64_t seed, int index) {
  return Rng(seed).fork(hash_tuple({kAgentRngTag, static_cast<std::uint64_t>(index)}));
}

}  // namespace garcia::agents
