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
  std::size_t failed = 0, crashed = 0;
  for (const auto& r : rows) {
    failed += r.reason.empty() ? 0 : 1;
    crashed += episode::ran_to_outcome(r) ? 0 : 1;
  }
  char wall[64] = "";
  if (wall_s >= 0) std::snprintf(wall, sizeof wall, ", %.1f s wall", wall_s);
  std::printf(
      "sweep: %zu episodes, %zu completed cleanly, %zu with a reason, %zu without an outcome%s; "
      "%s, %s\n",
      rows.size(), rows.size() - failed, failed, crashed, wall, summary.c_str(), agg_path.c_str());
  if (crashed > 0) {
    throw CommandError(5, std::to_string(crashed) + " of " + std::to_string(rows.size()) +
                              " episodes did not run to an outcome (crash, signal, wall-clock "
                              "kill, lost array task or no result.json); see their rows in " +
                              summary);
  }
}

}  // namespace garcia::cli
