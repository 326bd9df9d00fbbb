// summary.csv: one row per episode (a failed one carries its reason), with every axis value.
// The aggregate over groups of episodes is in sweep_aggregate.h (included here).
#pragma once

#include <string>
#include <vector>

#include "episode/sweep_aggregate.h"
#include "episode/sweep_runner.h"

namespace garcia::episode {

void write_summary_csv(const std::vector<SweepRow>& rows, const std::string& path);  // throws

// Did the episode run to an outcome (exited normally and wrote its result.json)? A sweep with
// an episode that did not exits non-zero (`arena sweep --help`).
bool ran_to_outcome(const SweepRow& r);

// The one word summary.csv, aggregate.csv and the table use for a row: its result's outcome
// when it ran to one; else "failed" when its process exited without a result (it could not
// run: a bad scenario, a plugin that does not load; the reason says why), or "crashed" when it
// did not exit (a signal, the wall-clock kill, a lost array task).
std::string row_outcome(const SweepRow& r);

// Quotes a CSV field when it holds a comma, quote or newline (RFC 4180).
std::string csv_field(const std::string& s);

}  // namespace garcia::episode
