#include "net/fault.h"

#include <cmath>
#include <stdexcept>

#include "core/rng.h"
#include "net/address.h"

namespace garcia::net {
namespace {

void check_probability(double p, const std::string& what) {
  if (!(p >= 0 && p <= 1)) {
    throw std::invalid_argument("fault injection: " + what + " = " + std::to_string(p) +
                                " is not a probability in [0, 1]");
  }
}

void check_rule(const FaultRule& r, const std::string& where) {
  check_probability(r.udp_drop, where + ".udp_drop");
  check_probability(r.tcp_drop, where + ".tcp_drop");
  check_probability(r.duplicate, where + ".duplicate");
  if (!(r.delay_s >= 0 && std::isfinite(r.delay_s))) {
    throw std::invalid_argument("fault injection: " + where + ".delay_s must be >= 0 seconds");
  }
  if (!(r.delay_jitter_s >= 0 && std::isfinite(r.delay_jitter_s))) {
    throw std::invalid_argument("fault injection: " + where +
                                ".delay_jitter_s must be >= 0 seconds");
  }
}

bool rule_active(const FaultRule& r) {
  return r.udp_drop > 0 || r.tcp_drop > 0 || r.delay_s > 0 || r.delay_jitter_s > 0 ||
         r.duplicate > 0;
}

// Distinct streams per purpose, so a drop draw and a delay draw are independent.
enum Purpose : std::uint64_t { kDrop = 1, kDelay = 2, kDuplicate = 3, kBurst = 4 };

}  // namespace

FaultInjector::FaultInjector(FaultConfig config) : config_(std::move(config)) {
  check_rule(config_.all, "all");
  active_ = rule_active(config_.all);
  for (std::size_t i = 0; i < config_.bursts.size(); ++i) {
    const LossBurst& b = config_.bursts[i];
    const std::string where = "bursts[" + std::to_string(i) + "]";
    check_probability(b.p, where + ".p");
    if (b.from < 0 || b.until < b.from) {
      throw std::invalid_argument("fault injection: " + where +
                                  " must start at or after 0 and end at or after its start");
    }
    active_ = active_ || (b.p > 0 && b.until > b.from);
  }
  for (std::size_t i = 0; i < config_.links.size(); ++i) {
    const LinkFault& l = config_.links[i];
    std::string where = "links[" + std::to_string(i) + "]";
    check_rule(l.rule, where);
    Link link{l.from == "*", l.to == "*", 0, 0, l.rule};
    auto resolve = [&](const std::string& text, std::uint32_t* out) {
      std::optional<std::uint32_t> a = parse_ipv4(text);
      if (!a) {
        throw std::invalid_argument("fault injection: " + where + " address '" + text +
                                    "' is neither a dotted IPv4 address nor *");
      }
      *out = *a;
    };
    if (!link.any_from) resolve(l.from, &link.from);
    if (!link.any_to) resolve(l.to, &link.to);
    links_.push_back(link);
    active_ = active_ || rule_active(l.rule);
  }
}

const FaultRule& FaultInjector::rule_for(std::uint32_t from, std::uint32_t to) const {
  for (auto it = links_.rbegin(); it != links_.rend(); ++it) {
    if ((it->any_from || it->from == from) && (it->any_to || it->to == to)) return it->rule;
  }
  return config_.all;
}

FaultDecision FaultInjector::decide(std::uint32_t from, std::uint32_t to, Transport t,
                                    std::uint64_t seq, SimNanos at) const {
  FaultDecision d;
  if (!active_) return d;
  const FaultRule& r = rule_for(from, to);
  const std::uint64_t tr = t == Transport::kUdp ? 0 : 1;
  auto draw = [&](Purpose p) { return hash_draw({config_.seed, p, from, to, tr, seq}); };
  double drop = t == Transport::kUdp ? r.udp_drop : r.tcp_drop;
  if (drop > 0 && draw(kDrop) < drop) {
    d.drop = true;
    return d;
  }
  for (std::size_t i = 0; i < config_.bursts.size(); ++i) {
    const LossBurst& b = config_.bursts[i];
    if (at < b.from || at >= b.until || !(b.p > 0)) continue;
    if (hash_draw({config_.seed, kBurst, i, from, to, tr, seq}) < b.p) {
      d.drop = true;
      return d;
    }
  }
  double delay = r.delay_s;
  if (r.delay_jitter_s > 0) delay += r.delay_jitter_s * draw(kDelay);
  d.delay = from_seconds(delay);
  d.duplicate = r.duplicate > 0 && draw(kDuplicate) < r.duplicate;
  return d;
}

}  // namespace garcia::net
