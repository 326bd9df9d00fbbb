// Sweeps through Slurm: the episodes of a sweep go to a cluster as one sbatch job array whose
// tasks each run a slice of them with `arena run` (slurm_script.h), into the same directory
// layout as a local sweep. Submit, wait (squeue polling), collect the rows for summary.csv and
// resume (resubmit only the episodes without a result) all start from the sweep directory.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "episode/slurm_sweep_file.h"
#include "episode/sweep_runner.h"

namespace garcia::episode {

// Writes every episode's scenario.json, <dir>/slurm-sweep.json and <dir>/slurm/submit-1.sbatch
// and submits it; returns the sweep as recorded (with the job id). `sweep.episodes` must be
// those of the spec, their outputs.dir under `dir`. Throws if sbatch refuses.
SlurmSweep submit_slurm_sweep(SlurmSweep sweep, const std::string& dir);

// Submits the episodes `indices` of a recorded sweep as a new job array with `options`
// (written as slurm/submit-<n>.sbatch) and records it. Returns the job id.
std::string submit_slurm_episodes(SlurmSweep& sweep, const std::string& dir,
                                  const std::vector<int>& indices, const SlurmOptions& options);

// Progress while waiting: episodes whose run ended so far, the total, and tasks still queued
// or running.
using SlurmProgress = std::function<void(std::size_t ended, std::size_t total, std::size_t active)>;

// Polls squeue every `poll` until no task of any submission can still run, recording the final
// task states in the sweep file. Throws if squeue keeps failing for `give_up` (the jobs may
// still run: collect later).
void wait_slurm_sweep(SlurmSweep& sweep, const std::string& dir, std::chrono::milliseconds poll,
                      const SlurmProgress& progress,
                      std::chrono::seconds give_up = std::chrono::seconds(120));

// The rows of every episode in product order, as a local sweep has them: an episode that ran
// through its `arena run` from its result and status files; one that did not, with the reason
// ("array task 12_3 ended before it ran this episode (time limit)"). Asks squeue about tasks
// it has no final state for (if squeue is there) and records what it learns. `active`, if
// given, gets per episode whether a task that may still run it is queued or running.
std::vector<SweepRow> collect_slurm_sweep(SlurmSweep& sweep, const std::string& dir,
                                          std::vector<bool>* active = nullptr);

// Episodes without a readable result.json (never submitted, lost with their task, killed),
// except those a live task may still run. In product order.
std::vector<int> slurm_episodes_to_resume(SlurmSweep& sweep, const std::string& dir);

}  // namespace garcia::episode
