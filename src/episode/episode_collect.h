// What a finished Rig (episode_rig.h) amounts to: per robot its decision, view of the
// assignment, final poses and behaviours; agreement, validity and cost of the assignment; the
// traffic counters, collisions, falls, trajectories and the outcome with its reason.
#pragma once

#include "episode/episode.h"
#include "episode/episode_rig.h"

namespace garcia::episode {

// Reads `rig` after run_rig returned `ran` (every thread stopped). With an external host, the
// result's scenario gets the targets and start cells the host announced.
EpisodeRun collect_result(const Scenario& s, Rig& rig, const RigRun& ran);

}  // namespace garcia::episode
