// summary.csv (one row per episode; a failed one carries its reason) and the per-allocator
// aggregate (aggregate.csv and a text table for the terminal).
#pragma once

#include <string>
#include <vector>

#include "episode/sweep_runner.h"

namespace garcia::episode {

// Per-allocator means over the episodes that completed; failures counted separately.
struct AllocatorAggregate {
  std::string allocator;            // name
  int episodes = 0;                 // rows of this allocator
  int failures = 0;                 // rows whose episode did not complete
  int invalid = 0;                  // completed rows with valid == false (a target held twice)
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

// Quotes a CSV field when it holds a comma, quote or newline (RFC 4180).
std::string csv_field(const std::string& s);

}  // namespace garcia::episode
