// Seeded stray traffic for the robustness tests: random bytes, oversized messages, protocol
// look-alikes with wrong counts, numbers and fields, and mutations of valid messages.
#pragma once

#include <string>

#include "core/rng.h"

namespace realnet {

// What a fuzzed message looks like; chosen at random by fuzz_message().
enum class FuzzKind { kRandomBytes, kOversized, kLookAlike, kMutated };

// One stray message. `own_ip` is the fuzzer's address, `robot_ip` the target's; field 1 is
// one of them, another address or garbage. Same Rng state, same message.
std::string fuzz_message(garcia::Rng& rng, const std::string& own_ip, const std::string& robot_ip,
                         FuzzKind* kind = nullptr);

}  // namespace realnet
