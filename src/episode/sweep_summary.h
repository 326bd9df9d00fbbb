// summary.csv (one row per episode; a failed one carries its reason) and the per-allocator
// aggregate (aggregate.csv and a text table for the terminal).
#pragma once

#include <string>
#include <vector>

#include "episode/sweep_runner.h"

namespace garcia::episode {

// Per-allocator means over the episodes that completed (every robot reached its target);
// failures (every other outcome, crashes included) counted separately.
struct AllocatorAggregate {
  std::string allocator;            // name
  int episodes = 0;                 // rows of this allocator
  int failures = 0;                 // rows whose episode did not complete
  int invalid = 0;                  // rows with a result whose valid is false (a target held
                                    // twice), whatever the outcome
  int not_reached = 0;              // rows whose outcome is not_reached
  int crashed = 0;                  // rows without an outcome (crash, signal, kill, no result)
  int robots_reached = 0;           // robots that reached their target, over rows with a result
  int robots_with_target = 0;       // robots that had a target, over the same rows
  double mean_gap_m = 0;            // mean cost gap to the optimal assignment
  double mean_gap_ratio = 0;        // mean relative gap
  double mean_decision_sim_s = 0;   // mean decision time, simulated
  double mean_decision_wall_s = 0;  // mean decision time, wall clock
  double mean_messages = 0;         // mean messages per episode
  double mean_collisions = 0;       // mean collisions per episode
};

void write_summary_csv(const std::vector<SweepRow>& rows, const std::string& path);  // throws
std::vector<AllocatorAggregate> aggregate(
    const std::vector<SweepRow>& rows);  // in first-seen order
void write_aggregate_csv(const std::vector<AllocatorAggregate>& agg, const std::string& path);
std::string format_aggregate_table(const std::vector<AllocatorAggregate>& agg);  // aligned text

// Did the episode run to an outcome (exited normally and wrote its result.json)? A sweep with
// an episode that did not exits non-zero (`arena sweep --help`).
bool ran_to_outcome(const SweepRow& r);

// Quotes a CSV field when it holds a comma, quote or newline (RFC 4180).
std::string csv_field(const std::string& s);

}  // namespace garcia::episode
