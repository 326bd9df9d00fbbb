// CBBA's scores on a cost matrix. A task's reward is a strictly decreasing function of the
// cost of reaching it along the agent's path (its arrival cost: robot-to-task cost to the
// first task, then task-to-task costs); a path's score is the sum of its tasks' rewards; the
// marginal score of a task is what inserting it at the best place of the path adds (the
// paper's c_ij[b_i] with the path p_i). With bundles of one the arrival is the matrix entry.
#pragma once

#include <span>
#include <vector>

#include "alloc/cost_matrix.h"

namespace garcia::alloc {

enum class CbbaScoreKind {
  kLinear,  // reward = c_max + 1 - arrival
  kExp,     // reward = exp(-arrival / scale): the paper's time-discounted reward
};

// The algorithm's parameters (the --param keys bundle_length, score, c_max, scale,
// max_rounds, quiet_rounds). Every agent of one decision must use the same values.
struct CbbaConfig {
  int bundle_length = 1;                       // L_t; 0 = no limit; 1 = CBAA
  CbbaScoreKind score = CbbaScoreKind::kLinear;  // the reward function
  double c_max = -1;    // linear: the reward's c_max; < 0 = derived from the problem
  double scale = -1;    // exp: the decay length; <= 0 = derived from the problem
  int max_rounds = 0;   // runner: stop after this many rounds (0 = derived, see cbba_runner.h)
  int quiet_rounds = 0; // runner: stop after this many rounds without change (0 = diameter)
};

// Fills what the config leaves to the problem, from the whole matrices (the centralized
// solve and the runner know them; agents over the wire must be given the same values):
// c_max = the largest finite robot-to-task cost plus (L-1) times the largest finite
// task-to-task cost (an upper bound of any arrival, so every reward is >= 1); scale = the
// largest finite robot-to-task cost (1 if that is not positive). `task_task` may be empty.
CbbaConfig resolve_cbba_config(CbbaConfig config, const CostMatrix& robot_task,
                               const CostMatrix& task_task);

// Where a task would go in a path and what it would add to the path's score.
struct CbbaInsertion {
  double marginal = 0;  // c_ij[b_i]: score of the path with the task minus without it
  int position = 0;     // its index in the path (0 = done first)
};

// One agent's scores: its row of robot-to-task costs, the task-to-task costs (needed only
// for bundles over one task) and the resolved config. Infinite costs are forbidden pairs:
// their reward is never positive, so they are never bid on. `task_task` may be 0 x 0 when
// bundle_length is 1.
class CbbaScorer {
 public:
  // Throws std::invalid_argument for NaN or -inf costs, a task_task of the wrong size when
  // bundles may hold more than one task, or an unresolved config.
  CbbaScorer(std::span<const double> own_costs, CostMatrix task_task, const CbbaConfig& config);
  double reward(double arrival) const;                   // the strictly decreasing function
  double path_score(const std::vector<int>& path) const; // sum of rewards along the path
  // The best place for `task` in `path` (earliest on ties) and its marginal score.
  CbbaInsertion best_insertion(const std::vector<int>& path, int task) const;
  int tasks() const { return static_cast<int>(own_.size()); }  // m

 private:
  std::vector<double> arrivals(const std::vector<int>& path) const;  // cost to each task
  std::vector<double> own_;          // robot-to-task costs
  CostMatrix task_task_;             // m x m, or 0 x 0 for bundles of one
  CbbaConfig config_;                // resolved
};

}  // namespace garcia::alloc
