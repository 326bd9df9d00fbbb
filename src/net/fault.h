// Seeded fault injection, applied by the receiving endpoint to each arriving message. Every
// decision is a pure function of (seed, sender, receiver, transport, per-link sequence), so
// it does not depend on thread timing: the k-th datagram from S as received at R always gets
// the same fate. Rules can differ per direction (link from -> to).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/sim_time.h"
#include "net/transport.h"

namespace garcia::net {

struct FaultRule {
  double udp_drop = 0;        // probability that a UDP datagram is lost, [0, 1]
  double tcp_drop = 0;        // probability that a TCP message is lost, [0, 1]
  double delay_s = 0;         // extra delay in simulated seconds added to every message, >= 0
  double delay_jitter_s = 0;  // plus a uniform extra in [0, jitter) simulated seconds, >= 0
  double duplicate = 0;       // probability that a delivered message arrives twice, [0, 1]
};

// A rule for one direction. "*" matches any address.
struct LinkFault {
  std::string from = "*";  // sender address (dotted) or "*"
  std::string to = "*";    // receiver address (dotted) or "*"
  FaultRule rule;          // applies to messages from -> to
};

struct FaultConfig {
  std::uint64_t seed = 1;        // the run's fault seed
  FaultRule all;                 // default for every link
  std::vector<LinkFault> links;  // per-direction overrides; the last match wins
};

struct FaultDecision {
  bool drop = false;       // lose it
  SimNanos delay = 0;      // hold it this long (simulated) before delivery
  bool duplicate = false;  // deliver a second copy
};

class FaultInjector {
 public:
  // Validates: probabilities in [0, 1], delays >= 0 and finite, addresses dotted or "*".
  // Throws std::invalid_argument naming the bad field.
  explicit FaultInjector(FaultConfig config);
  bool active() const { return active_; }  // any rule can change anything
  // The fate of message number `seq` (0-based, per sender, receiver and transport).
  FaultDecision decide(std::uint32_t from, std::uint32_t to, Transport t, std::uint64_t seq) const;
  const FaultConfig& config() const { return config_; }  // as given

 private:
  struct Link {
    bool any_from, any_to;
    std::uint32_t from, to;
    FaultRule rule;
  };
  const FaultRule& rule_for(std::uint32_t from, std::uint32_t to) const;
  FaultConfig config_;
  std::vector<Link> links_;
  bool active_ = false;
};

}  // namespace garcia::net
