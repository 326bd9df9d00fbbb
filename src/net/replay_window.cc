#include "net/replay_window.h"

namespace garcia::net {

ReplayWindow::Verdict ReplayWindow::check(std::uint64_t counter) const {
  if (!any_ || counter > highest_) return Verdict::kFresh;
  const std::uint64_t behind = highest_ - counter;
  if (behind >= kWindow) return Verdict::kTooOld;
  return seen_.test(behind) ? Verdict::kReplayed : Verdict::kFresh;
}

ReplayWindow::Verdict ReplayWindow::accept(std::uint64_t counter) {
  const Verdict v = check(counter);
  if (v != Verdict::kFresh) return v;
  if (!any_) {
    any_ = true;
    highest_ = counter;
    seen_.reset();
    seen_.set(0);
  } else if (counter > highest_) {
    const std::uint64_t shift = counter - highest_;
    seen_ = shift >= kWindow ? std::bitset<kWindow>{} : seen_ << shift;
    seen_.set(0);
    highest_ = counter;
  } else {
    seen_.set(highest_ - counter);
  }
  return v;
}

}  // namespace garcia::net
