// What a scenario's stall and loss events do, through the seams a real world would use
// (docs/missions.md, "Events"): a stall jams a robot's wheels (GarciaBody::set_wheels_blocked;
// the body reports what follows, as the Garcia does), a loss burst is a window of extra loss
// that the net's fault layer applies (net::LossBurst). The episode rig applies both; neither the
// bodies nor the net know of events.
#pragma once

#include <vector>

#include "core/sim_time.h"
#include "episode/scenario.h"
#include "net/fault.h"

namespace garcia::episode {

// Simulated seconds the built-in host repeats its setup and BEGIN under network.loss > 0.
inline constexpr double kLossResendForS = 10.0;

// The loss events of `s` as the fault layer's bursts: [at_s, at_s + for_s) at probability p.
std::vector<net::LossBurst> loss_bursts(const Scenario& s);

// How long the built-in host repeats its setup and BEGIN (HostScript::resend_for_s, counted
// from BEGIN): kLossResendForS under network.loss > 0, 0 (each sent once) otherwise; a loss
// burst that begins within the first kLossResendForS of the run, where the setup goes out,
// stretches it to kLossResendForS past the burst's end. A later burst leaves the host alone.
double setup_resend_for_s(const Scenario& s);

// The stall windows of a scenario's robots: a robot's wheels are jammed at `now` when a stall
// event of it covers now, [at_s, at_s + for_s); overlapping stalls of one robot jam it from the
// first start to the last end. A stall jams a failed robot's wheels too (a jam is mechanical).
class StallWindows {
 public:
  explicit StallWindows(const Scenario& s);
  bool empty() const { return empty_; }         // the scenario has no stall
  bool blocked(int robot, SimNanos now) const;  // robot's wheels jammed at `now`

 private:
  struct Window {
    SimNanos from = 0, until = 0;  // [from, until), simulated ns
  };
  std::vector<std::vector<Window>> windows_;  // per robot
  bool empty_ = true;
};

}  // namespace garcia::episode
