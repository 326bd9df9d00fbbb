// Seeded fault injection, applied by the receiving endpoint to each arriving message. Every
// decision is a pure function of (seed, sender, receiver, transport, per-link sequence, and,
// for loss bursts, the simulated time it arrives), so it does not depend on thread timing: the
// k-th datagram from S as received at R always gets the same fate. Rules can differ per
// direction (link from -> to); loss bursts are windows of simulated time the run supplies.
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

// A loss burst: every UDP datagram and TCP message arriving in [from, until) (simulated time at
// the receiver) is also lost with probability p, drawn apart from the link rule's own drop (and
// from every other burst's), so the loss is on top of the rule's: 1 - (1 - rule) (1 - p).
struct LossBurst {
  SimNanos from = 0;   // start, simulated ns
  SimNanos until = 0;  // end (exclusive), simulated ns, >= from
  double p = 0;        // drop probability, [0, 1]
};

struct FaultConfig {
  std::uint64_t seed = 1;         // the run's fault seed
  FaultRule all;                  // default for every link
  std::vector<LinkFault> links;   // per-direction overrides; the last match wins
  std::vector<LossBurst> bursts;  // extra loss in windows of time, every link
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
  // The fate of message number `seq` (0-based, per sender, receiver and transport), arriving
  // at simulated time `at`.
  FaultDecision decide(std::uint32_t from, std::uint32_t to, Transport t, std::uint64_t seq,
                       SimNanos at) const;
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
