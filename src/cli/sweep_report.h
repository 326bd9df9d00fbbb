// The end of every sweep, local or through Slurm: summary.csv and aggregate.csv in the sweep
// directory, the aggregate table and a closing line on stdout.
#pragma once

#include <string>
#include <vector>

#include "episode/sweep_runner.h"

namespace garcia::cli {

// Writes <out_dir>/summary.csv and aggregate.csv from `rows` and prints the table and the
// counts; `wall_s` (< 0: not known, left out) is the sweep's wall time. Throws CommandError(5)
// after writing them when an episode did not run to an outcome (crashed, killed, lost).
void report_sweep(const std::vector<episode::SweepRow>& rows, const std::string& out_dir,
                  double wall_s);

}  // namespace garcia::cli
