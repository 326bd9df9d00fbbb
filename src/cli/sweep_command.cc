// `arena sweep SPEC.json`: the cartesian product allocators (and allocator_plugins) x replans x
// planners x arenas x robots x targets x seeds x loss x radio ranges (docs/sweeps.md), each episode an `arena run` child process with its own ports and loopback block, up to the
// number of cores at a time. Writes summary.csv (one row per episode, failures with their
// reason) and aggregate.csv (per group of varied axis values) and prints the aggregate table. Exit
// 0 when every episode ran to an outcome (whatever it was), 5 when one crashed, was killed or wrote
// no result.
// `--backend slurm` hands the same episodes to a Slurm job array instead (sweep_slurm.cc).
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "cli/commands.h"
#include "cli/sweep_report.h"
#include "cli/sweep_slurm.h"
#include "core/log.h"
#include "episode/catalog.h"
#include "episode/fd_budget.h"
#include "episode/progress_line.h"
#include "episode/sweep_runner.h"
#include "episode/sweep_spec.h"
#include "episode/sweep_summary.h"
#include "physics/scene_builder.h"

namespace garcia::cli {

namespace {

struct SweepArgs {
  std::string spec;                // file
  std::optional<int> jobs;         // override
  std::optional<std::string> out;  // override
  std::optional<int> base_port;    // override
  double wall_limit_s = 900;       // per episode
  bool quiet = false;
  SlurmSweepArgs slurm;  // --backend, --wait, --slurm-*
};

std::string self_exe() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("sweep: cannot find the arena binary (/proc/self/exe)");
  return std::string(buf, static_cast<std::size_t>(n));
}

void sweep(const SweepArgs& a) {
  episode::SweepSpec spec = episode::load_sweep_spec_file(a.spec);
  if (a.jobs) spec.jobs = *a.jobs;
  if (a.out) spec.out = *a.out;
  if (a.base_port) spec.base_port = *a.base_port;
  const auto episodes = episode::expand_sweep(spec, episode::builtin_catalog(default_models_dir()));
  if (a.slurm.backend == "slurm") {
    slurm_sweep(spec, episodes, a.slurm, self_exe(), a.wall_limit_s, a.quiet);
    return;
  }
  // Each episode is its own process and raises its own limit; the children inherit ours, so a
  // team this machine cannot hold is refused here, before any episode starts.
  int most = 0;
  for (const episode::SweepEpisode& e : episodes) {
    most = std::max(most, static_cast<int>(e.scenario.robots.size()));
  }
  episode::ensure_fd_limit(most);
  std::filesystem::create_directories(spec.out);

  episode::SweepRunOptions ro;
  ro.arena_exe = self_exe();
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  ro.jobs = spec.jobs > 0 ? spec.jobs : static_cast<int>(cores);
  ro.episode_wall_limit_s = a.wall_limit_s;
  ro.extra_args = {"--log-level", "warn"};
  std::printf("sweep: %zu episodes, %d at a time, into %s/\n", episodes.size(), ro.jobs,
              spec.out.c_str());
  std::fflush(stdout);

  episode::ProgressLine progress(!a.quiet);
  const auto start = std::chrono::steady_clock::now();
  const auto rows = episode::run_sweep(
      episodes, ro, [&](const std::vector<episode::SweepRow>& done, std::size_t total) {
        std::size_t failed = 0;
        for (const auto& r : done) failed += r.reason.empty() ? 0 : 1;
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        // Time left from the mean wall time per finished episode so far.
        const double left = done.empty() ? 0.0 : el / done.size() * (total - done.size());
        char line[200];
        std::snprintf(line, sizeof line,
                      "episodes %zu/%zu done, %zu not completed, %.1f s, about %.0f s left",
                      done.size(), total, failed, el, left);
        progress.update(line);
      });
  progress.finish();
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report_sweep(rows, spec.out, el);  // throws CommandError(5) when an episode has no outcome
}

}  // namespace

CLI::App* add_sweep_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run the cartesian product of a sweep spec (schemas/sweep.schema.json, docs/sweeps.md) "
      "as parallel `arena run` processes. Axes (a left-out one keeps the base scenario's "
      "value): allocators (built-in names; NAME+vfc with relays through fusion centres) and "
      "allocator_plugins (shared libraries: each plugin's allocator joins the allocators "
      "axis), replans (mission.replan: none, on-idle, autonomous, on-change), planners, "
      "arenas, robots (counts), targets (counts, or \"robots\"), seeds (a list, or "
      "{\"from\", \"count\"}), loss (rates), radio_ranges (radio.range_m in metres; a "
      "perfect base radio becomes a disc). Paths in the spec "
      "(base, allocator_plugins, out) are relative to the spec file's directory; --out is "
      "relative to the current directory. Writes into out: "
      "summary.csv (one row per episode, a failed one with its reason) and aggregate.csv "
      "(one row per combination of the varied axes, seeds as replicates: counts, reached %, "
      "agreement % and valid %, "
      "and mean, sd and 95% CI of cost gap, decision time, messages, collisions, path length "
      "and time to reach over every episode with an outcome). Exit "
      "status: 0 every episode ran to an outcome (completed or not: see summary.csv), 5 an "
      "episode failed (exited without a result.json) or crashed (a signal, the wall-clock "
      "kill), 1 bad spec or option");
  auto a = std::make_shared<SweepArgs>();
  // No ExistingFile check (it would hide an unknown option); loading names a missing file.
  // Not required(): `arena sweep collect DIR` has none; the callback asks for it.
  cmd->add_option("spec", a->spec, "Sweep spec JSON file");
  cmd->add_option("--jobs,-j", a->jobs,
                  "Parallel episodes; default: the spec's jobs, 0 = number of cores")
      ->check(CLI::Range(0, 256));
  cmd->add_option("--out", a->out,
                  "Output directory, relative to the current directory; default: the spec's "
                  "out, relative to the spec file (sweep-out beside it)");
  cmd->add_option("--base-port", a->base_port,
                  "Episode k uses UDP base+2k, TCP base+2k+1; default: the spec's, 30000")
      ->check(CLI::Range(1024, 65000));
  cmd->add_option("--episode-wall-limit", a->wall_limit_s,
                  "Kill an episode after this many wall seconds")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet,-q", a->quiet, "No progress line");
  add_slurm_sweep_options(cmd, &a->slurm);
  cmd->callback([a, cmd] {
    if (!cmd->get_subcommands().empty()) return;  // collect / resume ran
    if (a->spec.empty()) throw CLI::RequiredError("spec");
    sweep(*a);
  });
  return cmd;
}

}  // namespace garcia::cli
