#include "episode/event_effects.h"

#include <algorithm>

namespace garcia::episode {

std::vector<net::LossBurst> loss_bursts(const Scenario& s) {
  std::vector<net::LossBurst> out;
  for (const EventSpec& e : s.events) {
    if (e.kind != EventKind::kLoss) continue;
    out.push_back({from_seconds(e.at_s), from_seconds(e.at_s + e.for_s), e.p});
  }
  return out;
}

double setup_resend_for_s(const Scenario& s) {
  double out = s.network.loss > 0 ? kLossResendForS : 0;
  for (const EventSpec& e : s.events) {
    if (e.kind == EventKind::kLoss && e.p > 0 && e.at_s < kLossResendForS) {
      out = std::max(out, e.at_s + e.for_s + kLossResendForS);
    }
  }
  return out;
}

StallWindows::StallWindows(const Scenario& s) : windows_(s.robots.size()) {
  for (const EventSpec& e : s.events) {
    if (e.kind != EventKind::kStall || e.robot < 0 ||
        e.robot >= static_cast<int>(windows_.size())) {
      continue;  // check_mission refused a bad index already
    }
    windows_[static_cast<std::size_t>(e.robot)].push_back(
        {from_seconds(e.at_s), from_seconds(e.at_s + e.for_s)});
    empty_ = false;
  }
}

bool StallWindows::blocked(int robot, SimNanos now) const {
  if (robot < 0 || robot >= static_cast<int>(windows_.size())) return false;
  const std::vector<Window>& w = windows_[static_cast<std::size_t>(robot)];
  return std::any_of(w.begin(), w.end(),
                     [now](const Window& x) { return now >= x.from && now < x.until; });
}

}  // namespace garcia::episode
