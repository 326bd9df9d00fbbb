#include "cli/sweep_slurm.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "cli/sweep_report.h"
#include "episode/progress_line.h"
#include "episode/slurm_backend.h"
#include "episode/slurm_sweep_file.h"

namespace garcia::cli {

namespace {

using Clock = std::chrono::steady_clock;

episode::SlurmOptions with_overrides(episode::SlurmOptions o, const SlurmSweepArgs& a) {
  if (a.partition) o.partition = *a.partition;
  if (a.time) o.time = *a.time;
  if (a.array_parallelism) o.array_parallelism = *a.array_parallelism;
  if (a.episodes_per_task) o.episodes_per_task = *a.episodes_per_task;
  o.sbatch_args.insert(o.sbatch_args.end(), a.sbatch_args.begin(), a.sbatch_args.end());
  try {
    episode::check_slurm_options(o, "sweep: slurm.");
  } catch (const std::invalid_argument& e) {
    throw CommandError(2, e.what());
  }
  return o;
}

// Waits for every array of the sweep with a progress line, then collects and reports.
void wait_and_report(episode::SlurmSweep& sweep, const std::string& dir, const SlurmSweepArgs& a,
                     bool quiet, Clock::time_point start) {
  {
    episode::ProgressLine progress(!quiet);
    episode::wait_slurm_sweep(
        sweep, dir, std::chrono::milliseconds(static_cast<long>(a.poll_s * 1000)),
        [&](std::size_t ended, std::size_t total, std::size_t active) {
          const double el = std::chrono::duration<double>(Clock::now() - start).count();
          char line[200];
          std::snprintf(line, sizeof line,
                        "episodes %zu/%zu ran, %zu array tasks queued or running, %.1f s", ended,
                        total, active, el);
          progress.update(line);
        });
  }
  const auto rows = episode::collect_slurm_sweep(sweep, dir);
  report_sweep(rows, dir, std::chrono::duration<double>(Clock::now() - start).count());
}

void print_submitted(const episode::SlurmSweep& sweep, const std::string& dir, std::size_t episodes,
                     bool wait) {
  const auto& sub = sweep.submissions.back();
  std::printf("sweep: %zu episodes as Slurm job array %s (%zu tasks, %s), into %s/\n", episodes,
              sub.job_id.c_str(), sub.tasks.size(), sub.script.c_str(), dir.c_str());
  if (!wait) {
    std::printf("sweep: when it ends: arena sweep collect %s (or resume %s for lost episodes)\n",
                dir.c_str(), dir.c_str());
  }
  std::fflush(stdout);
}

}  // namespace

void add_slurm_sweep_options(CLI::App* cmd, SlurmSweepArgs* a, bool backend) {
  if (backend) {
    cmd->add_option("--backend", a->backend,
                    "local: a process pool on this machine; slurm: one sbatch job array whose "
                    "tasks each run a slice of the episodes (see `arena sweep collect`)")
        ->capture_default_str()
        ->check(CLI::IsMember({"local", "slurm"}));
  }
  cmd->add_flag("--wait", a->wait,
                "slurm: wait for the job array to end (squeue), then write the summary");
  cmd->add_option("--slurm-partition", a->partition, "slurm: sbatch --partition");
  cmd->add_option("--slurm-time", a->time,
                  "slurm: sbatch --time of each array task (minutes, HH:MM:SS, D-HH:MM:SS)");
  cmd->add_option("--slurm-array-parallelism", a->array_parallelism,
                  "slurm: at most this many array tasks at once (--array=...%N)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--slurm-episodes-per-task", a->episodes_per_task,
                  "slurm: episodes one array task runs in turn; default: the spec's, 1")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--slurm-arg", a->sbatch_args,
                  "slurm: one more sbatch option, as --slurm-arg=--account=x (repeatable)")
      ->expected(1)  // one value per occurrence: a following spec is not an sbatch option
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--slurm-poll", a->poll_s, "slurm: seconds between squeue polls with --wait")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
}

void slurm_sweep(const episode::SweepSpec& spec, const std::vector<episode::SweepEpisode>& eps,
                 const SlurmSweepArgs& a, const std::string& arena_exe, double wall_limit_s,
                 bool quiet) {
  const auto start = Clock::now();
  episode::SlurmSweep sweep;
  sweep.arena_exe = arena_exe;
  sweep.arena_args = {"--log-level", "warn"};
  sweep.episode_wall_limit_s = wall_limit_s;
  sweep.options = with_overrides(spec.slurm, a);
  sweep.episodes = eps;
  sweep = episode::submit_slurm_sweep(std::move(sweep), spec.out);
  print_submitted(sweep, spec.out, eps.size(), a.wait);
  if (a.wait) wait_and_report(sweep, spec.out, a, quiet, start);
}

CLI::App* add_sweep_collect_command(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand(
      "collect",
      "Write summary.csv and aggregate.csv of a sweep run through Slurm (--backend slurm) from "
      "its directory, as a local sweep does; an episode its array task did not run to the end "
      "is a row with the reason");
  auto dir = std::make_shared<std::string>();
  auto wait = std::make_shared<bool>(false);
  cmd->add_option("dir", *dir, "The sweep directory (the spec's out)")->required();
  cmd->add_flag("--wait", *wait, "Wait for its job arrays to end first");
  cmd->callback([dir, wait] {
    const auto start = Clock::now();
    episode::SlurmSweep sweep = episode::read_slurm_sweep(*dir);
    if (*wait) {
      SlurmSweepArgs a;
      wait_and_report(sweep, *dir, a, false, start);
      return;
    }
    report_sweep(episode::collect_slurm_sweep(sweep, *dir), *dir, -1);
  });
  return cmd;
}

CLI::App* add_sweep_resume_command(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand(
      "resume",
      "Submit again, as a new job array, only the episodes of a Slurm sweep that have no "
      "result (their array task was lost: time limit, node failure, scancel); the other "
      "episodes keep theirs");
  auto dir = std::make_shared<std::string>();
  auto a = std::make_shared<SlurmSweepArgs>();
  auto quiet = std::make_shared<bool>(false);
  cmd->add_option("dir", *dir, "The sweep directory (the spec's out)")->required();
  add_slurm_sweep_options(cmd, a.get(), false);
  cmd->add_flag("--quiet,-q", *quiet, "No progress line");
  cmd->callback([dir, a, quiet] {
    const auto start = Clock::now();
    episode::SlurmSweep sweep = episode::read_slurm_sweep(*dir);
    const auto missing = episode::slurm_episodes_to_resume(sweep, *dir);
    if (missing.empty()) {
      std::printf(
          "sweep: every episode of %s has a result or is still queued; nothing to "
          "resume\n",
          dir->c_str());
    } else {
      const auto options = with_overrides(sweep.options, *a);
      episode::submit_slurm_episodes(sweep, *dir, missing, options);
      print_submitted(sweep, *dir, missing.size(), a->wait);
    }
    if (a->wait) wait_and_report(sweep, *dir, *a, *quiet, start);
  });
  return cmd;
}

}  // namespace garcia::cli
