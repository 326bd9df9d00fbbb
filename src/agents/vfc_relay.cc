#include "agents/vfc_relay.h"

#include "net/address.h"

namespace garcia::agents {

namespace {

constexpr std::size_t kSeenLimit = 1 << 16;  // texts remembered before the memory starts afresh

std::uint64_t text_hash(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bits
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

VfcRelay::VfcRelay(std::string self, double neighbour_s)
    : self_(std::move(self)), neighbour_ns_(from_seconds(neighbour_s)) {}

bool VfcRelay::near(const std::pair<const std::string, SimNanos>& n, SimNanos now) const {
  return now - n.second <= neighbour_ns_;
}

void VfcRelay::heard(const std::string& from, SimNanos now) {
  if (from != self_) neighbours_[from] = now;
}

void VfcRelay::announced(const std::string& from, const std::string& vfc) {
  if (from != self_) groups_[from] = vfc;
}

std::string VfcRelay::vfc(SimNanos now) const {
  std::string best = self_;
  for (const auto& n : neighbours_) {
    if (near(n, now) && net::address_less(n.first, best)) best = n.first;
  }
  return best;
}

bool VfcRelay::announce_due(SimNanos now) {
  const std::string v = vfc(now);
  if (v == announced_) return false;
  announced_ = v;
  return true;
}

bool VfcRelay::is_vfc(SimNanos now) const {
  if (vfc(now) == self_) return true;
  for (const auto& n : neighbours_) {
    if (!near(n, now)) continue;
    auto g = groups_.find(n.first);
    if (g != groups_.end() && g->second == self_) return true;
  }
  return false;
}

std::vector<std::string> VfcRelay::forward(const net::Message& m, const std::string& text,
                                           const std::string& via, SimNanos now) {
  std::vector<std::string> out;
  if (!seen_.insert(text_hash(text)).second) return out;  // forwarded (or sent) before
  if (seen_.size() > kSeenLimit) seen_.clear();
  const std::string own = vfc(now);
  const bool centre = is_vfc(now);
  for (const auto& n : neighbours_) {
    const std::string& to = n.first;
    if (!near(n, now) || to == via || to == m.sender) continue;
    auto g = groups_.find(to);
    const bool other_group = g == groups_.end() || g->second != own;  // unknown: maybe another
    if (centre || to == own || other_group) out.push_back(to);
  }
  forwarded_ += static_cast<long long>(out.size());
  return out;
}

}  // namespace garcia::agents
