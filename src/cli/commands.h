// The arena subcommands. Each is built in its own file by one add_*() function that adds a
// CLI11 subcommand with its options and a callback; main.cc holds the one registration list.
// A callback reports failure by throwing garcia::cli::CommandError (exit code + message) or
// any std::exception (exit 1); main catches, prints and exits.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

namespace garcia::cli {

// Thrown by a command to end the program with a message and a given exit status.
class CommandError : public std::runtime_error {
 public:
  CommandError(int exit_code, const std::string& what)
      : std::runtime_error(what), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }  // process exit status

 private:
  int exit_code_;  // non-zero
};

// `arena bench <what>`: the parent subcommand; each layer adds its own child below.
CLI::App* add_bench_command(CLI::App& app);

// `arena demo`: short headless physics demo writing <out>/demo.json (demo_command.cc).
CLI::App* add_demo_command(CLI::App& app);
// `arena bench physics`: physics real-time factor and peak memory (bench_physics.cc).
CLI::App* add_bench_physics_command(CLI::App& bench);
// `arena bench render`: ms per top-down frame at given sizes (bench_render.cc).
CLI::App* add_bench_render_command(CLI::App& bench);

// `arena agent`: one robot as a standalone process (agent_command.cc).
CLI::App* add_agent_command(CLI::App& app);

// `arena run [SCENARIO.json]`: one episode, result files out (run_command.cc).
CLI::App* add_run_command(CLI::App& app);
// `arena sweep SPEC.json`: parallel episodes, summary.csv (sweep_command.cc).
CLI::App* add_sweep_command(CLI::App& app);
// `arena sweep collect DIR` / `resume DIR`: a Slurm sweep's summary, its lost episodes again
// (sweep_slurm.cc).
CLI::App* add_sweep_collect_command(CLI::App& sweep);
CLI::App* add_sweep_resume_command(CLI::App& sweep);
// `arena report DIR`: report.html and PNG plots of a sweep or episode (report_command.cc).
CLI::App* add_report_command(CLI::App& app);
// `arena view DIR`: DIR/replay.html, the episode's replay page (view_command.cc).
CLI::App* add_view_command(CLI::App& app);
// `arena export DIR --mcap FILE`: the episode as an MCAP recording (view_command.cc).
CLI::App* add_export_command(CLI::App& app);
// After `arena run`: the replay page when `page`, the MCAP file when `mcap_path` is not ""
// (view_command.cc); throws CommandError like the commands.
void write_run_views(const std::string& dir, bool page, const std::string& mcap_path,
                     const std::string& compression);
// `arena render DIR`: paths.png / frames from a result directory (render_command.cc).
CLI::App* add_render_command(CLI::App& app);
// `arena list`: arenas, allocators, planners (list_command.cc).
CLI::App* add_list_command(CLI::App& app);
// `arena bench episode`: episode wall time and real-time factor (bench_episode.cc).
CLI::App* add_bench_episode_command(CLI::App& bench);

// `arena allocate`: one allocator on a CSV cost matrix, JSON out (allocate_command.cc).
CLI::App* add_allocate_command(CLI::App& app);
// `arena bench alloc`: allocator solve times, hungarian vs scipy (bench_alloc.cc).
CLI::App* add_bench_alloc_command(CLI::App& bench);

// `arena controller`: the host's interactive menu (controller_command.cc).
CLI::App* add_controller_command(CLI::App& app);
// `arena bench net`: control auth's bytes and time per message (bench_net.cc).
CLI::App* add_bench_net_command(CLI::App& bench);
// `arena rogue`: a rogue robot spoofing the team's addresses (rogue_command.cc, docs/security.md).
CLI::App* add_rogue_command(CLI::App& app);

}  // namespace garcia::cli
