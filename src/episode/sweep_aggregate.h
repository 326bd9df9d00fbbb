// The aggregate of a sweep: one group per combination of axis values other than the seed
// (allocator, replan, planner, arena, robots, targets, loss), so every varied axis gets its own rows
// and the seeds are the replicates. Counts cover every row; means, standard deviations and 95%
// confidence half-widths cover every episode that ran to an outcome (completed or not), so a
// failed episode is counted, never silently dropped from a mean.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "episode/sweep_runner.h"

namespace garcia::episode {

// A sample's size, mean, standard deviation (n - 1) and 95% confidence half-width (Student t).
struct Stat {
  int n = 0;        // values in the sample
  double mean = 0;  // 0 when n == 0
  double sd = 0;    // 0 when n < 2
  double ci95 = 0;  // t(0.975, n - 1) * sd / sqrt(n); 0 when n < 2
};
Stat describe(const std::vector<double>& values);  // the Stat of `values`

struct GroupAggregate {
  // The group: the axis values its rows share.
  std::string allocator, planner, arena;
  std::string replan;  // mission.replan of its rows
  int robots = 0, targets = 0;
  double loss = 0;
  double radio_range = 0;  // radio.range_m of its rows (0: no radio_ranges axis)
  // Counts over every row of the group.
  int episodes = 0;            // rows
  int completed = 0;           // outcome completed (exit 0)
  int failures = 0;            // rows that did not complete (any other outcome, or none)
  int not_reached = 0;         // outcome not_reached
  int failed = 0;              // exited without a result (could not run; row_outcome "failed")
  int crashed = 0;             // did not exit: signal, wall-clock kill, lost array task
  int invalid = 0;             // rows whose result says valid false
  int with_result = 0;         // rows with a result.json
  int agreed = 0;              // of those, agreement true (every robot decided, views equal)
  int valid = 0;               // of those, valid true (every robot decided, no target twice)
  double agreement_pct() const;  // 100 * agreed / with_result (0 if none)
  double valid_pct() const;      // 100 * valid / with_result (0 if none)
  int robots_reached = 0;      // robots that reached their target (rows with a result)
  int robots_with_target = 0;  // robots that had a target (same rows)
  double reached_pct() const;  // 100 * robots_reached / robots_with_target (0 if none)
  std::map<std::string, int> failure_outcomes;  // failures by row_outcome
  std::string failures_text() const;            // "not_reached 3; time_limit 1", "" if none
  // Per-episode values over the rows that ran to an outcome.
  Stat gap_m;             // chosen - optimal assignment cost (rows with a decision)
  Stat gap_ratio;         // the same relative to the optimum
  Stat decision_sim_s;    // decision time, simulated
  Stat decision_wall_s;   // decision time, wall clock
  Stat messages;          // messages on the wire
  Stat collisions;        // contacts recorded (robot-robot and robot-obstacle)
  Stat robot_collisions;  // of which between two robots
  Stat path_m;            // mean metres driven per robot with a target
  Stat reach_s;           // mean arrival time of the robots that reached (rows with one)
  Stat makespan_s;        // mission: the last service time (rows that served a target)
  Stat latency_mean_s;    // mission: mean appear-to-served time (same rows)
  Stat wasted_m;          // mission: travel toward targets a drive did not serve, whole team
};

// What one episode's result.json gives the aggregate beyond its summary fields.
struct EpisodeMetrics {
  int collisions = 0;        // contacts recorded
  int robot_collisions = 0;  // of which between two robots
  double path_m = -1;        // mean metres driven per robot with a target (-1: none had one)
  double reach_s = -1;       // mean arrival time of the robots that reached (-1: none did)
};
EpisodeMetrics episode_metrics(const nlohmann::json& result);

std::vector<GroupAggregate> aggregate(const std::vector<SweepRow>& rows);  // first-seen order
void write_aggregate_csv(const std::vector<GroupAggregate>& agg, const std::string& path);
// An aligned text table; its first column names only the axes that vary between groups.
std::string format_aggregate_table(const std::vector<GroupAggregate>& agg);

}  // namespace garcia::episode
