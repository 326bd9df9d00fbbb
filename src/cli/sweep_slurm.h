// `arena sweep SPEC --backend slurm`: its options and the submission (sweep_slurm.cc, which
// also has `arena sweep collect|resume DIR`, declared in commands.h), through
// episode/slurm_backend.h.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "episode/sweep_spec.h"

namespace garcia::cli {

// The Slurm options of `arena sweep` and `arena sweep resume`; unset ones keep the spec's.
struct SlurmSweepArgs {
  std::string backend = "local";         // local (process pool) or slurm
  bool wait = false;                     // wait for the array, then collect
  std::optional<std::string> partition;  // --slurm-partition
  std::optional<std::string> time;       // --slurm-time
  std::optional<int> array_parallelism;  // --slurm-array-parallelism
  std::optional<int> episodes_per_task;  // --slurm-episodes-per-task
  std::vector<std::string> sbatch_args;  // --slurm-arg (repeatable), after the spec's
  double poll_s = 2;                     // --slurm-poll: squeue every this often
};

// Adds --backend, --wait and the --slurm-* options to `cmd` (the backend only if `backend`).
void add_slurm_sweep_options(CLI::App* cmd, SlurmSweepArgs* a, bool backend = true);

// Submits the episodes of `spec` as a job array running `arena_exe`; with --wait, waits for it
// and writes the summary as a local sweep does.
void slurm_sweep(const episode::SweepSpec& spec, const std::vector<episode::SweepEpisode>& eps,
                 const SlurmSweepArgs& a, const std::string& arena_exe, double wall_limit_s,
                 bool quiet);

}  // namespace garcia::cli
