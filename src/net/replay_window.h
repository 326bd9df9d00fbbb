// The anti-replay window of one sender's channel (RFC 4303 section 3.4.3, as IPsec ESP does):
// the highest counter accepted so far and a bitmap of the kWindow counters at and below it.
// A counter above the highest slides the window up; one inside it is accepted once; one at
// or below highest - kWindow is refused as too old. Tolerates the reordering and loss UDP
// causes within the window. Pure; the caller updates it only after the tag verified.
#pragma once

#include <bitset>
#include <cstdint>

namespace garcia::net {

class ReplayWindow {
 public:
  static constexpr std::uint64_t kWindow = 128;  // counters remembered below the highest
  enum class Verdict {
    kFresh,     // never seen and inside (or above) the window: accept
    kReplayed,  // seen before
    kTooOld,    // below the window: cannot tell, refuse
  };
  Verdict check(std::uint64_t counter) const;         // what accept() would say, without changing
  Verdict accept(std::uint64_t counter);              // check, and remember it when fresh
  bool empty() const { return !any_; }                // nothing accepted yet
  std::uint64_t highest() const { return highest_; }  // highest counter accepted

 private:
  bool any_ = false;
  std::uint64_t highest_ = 0;
  std::bitset<kWindow> seen_;  // bit i: counter highest_ - i was accepted
};

}  // namespace garcia::net
