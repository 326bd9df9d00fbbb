#include "cli/sweep_report.h"

#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "episode/sweep_summary.h"

namespace garcia::cli {

void report_sweep(const std::vector<episode::SweepRow>& rows, const std::string& out_dir,
                  double wall_s) {
  const std::string summary = (std::filesystem::path(out_dir) / "summary.csv").string();
  const std::string agg_path = (std::filesystem::path(out_dir) / "aggregate.csv").string();
  episode::write_summary_csv(rows, summary);
  const auto agg = episode::aggregate(rows);
  episode::write_aggregate_csv(agg, agg_path);
  std::printf("%s", episode::format_aggregate_table(agg).c_str());
  std::size_t with_reason = 0, no_outcome = 0, crashed = 0;
  for (const auto& r : rows) {
    with_reason += r.reason.empty() ? 0 : 1;
    no_outcome += episode::ran_to_outcome(r) ? 0 : 1;
    crashed += episode::row_outcome(r) == "crashed" ? 1 : 0;
  }
  const std::size_t failed = no_outcome - crashed;  // exited without a result
  char wall[64] = "";
  if (wall_s >= 0) std::snprintf(wall, sizeof wall, ", %.1f s wall", wall_s);
  std::printf(
      "sweep: %zu episodes, %zu completed cleanly, %zu with a reason, %zu without an outcome "
      "(%zu failed, %zu crashed)%s; %s, %s\n",
      rows.size(), rows.size() - with_reason, with_reason, no_outcome, failed, crashed, wall,
      summary.c_str(), agg_path.c_str());
  if (no_outcome > 0) {
    throw CommandError(5, std::to_string(no_outcome) + " of " + std::to_string(rows.size()) +
                              " episodes did not run to an outcome (" + std::to_string(failed) +
                              " failed: exited without a result; " + std::to_string(crashed) +
                              " crashed: a signal, the wall-clock kill or a lost array task); "
                              "see their rows and reasons in " + summary);
  }
}

}  // namespace garcia::cli
