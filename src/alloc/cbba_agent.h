// One agent of the consensus-based bundle algorithm (Choi, Brunet and How, IEEE T-RO 2009),
// with no transport: the caller moves its messages. Each iteration the agent builds its
// bundle (phase 1: add the task of highest marginal score it can outbid, until the bundle is
// full or nothing can be won), broadcasts message() to the agents in range, and feeds what
// it hears to receive() (phase 2: Table I per task, then the release of every task after the
// first one it was outbid on). Agents are indexed 0..n-1, the same on every agent.
#pragma once

#include <span>
#include <vector>

#include "alloc/cbba_message.h"
#include "alloc/cbba_score.h"

namespace garcia::alloc {

class CbbaAgent {
 public:
  // Agent `self` of `agents`, with its own row of robot-to-task costs (+inf: a task it may
  // not take), the task-to-task costs (0 x 0 for bundles of one) and a resolved config.
  // Throws std::invalid_argument on bad sizes, NaN costs or an unresolved config.
  CbbaAgent(int self, int agents, std::span<const double> own_costs, CostMatrix task_task,
            const CbbaConfig& config);

  // Phase 1 at time `time` (> 0): grows the bundle. Returns true if it added a task.
  bool build_bundle(double time);
  // What it broadcasts now: y_i, z_i, s_i.
  CbbaMessage message() const;
  // Phase 2 for a message from agent `from` received at `time` (> 0, not decreasing). Returns
  // true if a bid, a winner or the bundle changed. Throws std::invalid_argument (state left
  // as it was) for a sender out of range or itself, vectors of the wrong length, winners
  // outside -1..n-1, negative or non-finite bids, non-finite timestamps or a bad time.
  bool receive(int from, const CbbaMessage& message, double time);
  // A new agent joins the index space at `at` (0..n): agents from `at` on, this one too, move
  // up by one, in every winner and timestamp, so agents that order indices the same way (by
  // address, over the wire) keep breaking ties alike. Throws std::invalid_argument if `at` is
  // outside 0..n.
  void add_agent(int at);
  // True once nothing has changed for `quiet` time units (e.g. diameter x round period).
  bool converged(double now, double quiet) const;

  int self() const { return self_; }
  int agents() const { return static_cast<int>(timestamps_.size()); }  // n
  int tasks() const { return scorer_.tasks(); }                         // m
  const std::vector<int>& bundle() const { return bundle_; }  // b_i: tasks in the order added
  const std::vector<int>& path() const { return path_; }      // p_i: the same, in driving order
  const std::vector<double>& bids() const { return bids_; }   // y_i
  const std::vector<int>& winners() const { return winners_; }         // z_i (-1: none)
  const std::vector<double>& timestamps() const { return timestamps_; }  // s_i
  double path_score() const { return scorer_.path_score(path_); }       // its plan's score

 private:
  void check_message(int from, const CbbaMessage& message, double time) const;  // throws
  bool release_after_outbid();  // drops the bundle from the first task it no longer wins

  int self_;                        // i
  CbbaScorer scorer_;               // rewards and insertions
  int max_bundle_;                  // L_t resolved (m when unlimited)
  std::vector<int> bundle_, path_;  // b_i, p_i
  std::vector<double> bids_;        // y_i (0: none)
  std::vector<int> winners_;        // z_i
  std::vector<double> timestamps_;  // s_i (0: never heard)
  double last_change_ = -1;         // time of the last change (-1: not built yet)
  bool built_ = false;              // build_bundle() has run once
};

}  // namespace garcia::alloc
