// The `mission` section of result.json from what a run left behind (docs/missions.md): each
// robot's decision records, the tracker's served and cancelled targets, the trajectories and
// the message count. Pure: tests build the inputs by hand.
#pragma once

#include <optional>
#include <vector>

#include "agents/agent_result.h"
#include "episode/mission_tracker.h"
#include "episode/result.h"
#include "episode/trajectory_csv.h"

namespace garcia::episode {

// Decisions that began within this many simulated seconds of a round's first BEGIN belong to
// that round (a robot pulled in by a peer's query begins a little later than the others).
inline constexpr double kRoundGapS = 0.5;

struct MissionInputs {
  const Scenario* scenario = nullptr;                         // as run
  std::vector<agents::AgentResult> agents;                    // robot i's result (index order)
  std::vector<TargetState> targets;                           // from the tracker
  const std::vector<TrajectorySample>* trajectory = nullptr;  // ground truth samples
  std::vector<double> path_length_m;                          // robot i's ground-truth path length
  std::vector<std::optional<double>> failed_s;  // robot i's failure time (null: never)
  std::vector<double> failed_for_s;             // robot i's total time failed
  double end_s = 0;                             // simulated end of the run
  std::uint64_t messages = 0;                   // messages sent (all endpoints)
  int interruptions = 0;                        // rounds that flushed moving robots
};

// The scenario index of decision `d`'s own target (by its cell in d.targets), -1 when none.
int scenario_target(const Scenario& s, const agents::DecisionRecord& d);
// Start times of the rounds (decisions grouped by BEGIN within kRoundGapS), ascending.
std::vector<double> round_starts(const std::vector<agents::AgentResult>& agents);
MissionOut mission_out(const MissionInputs& in);

}  // namespace garcia::episode
