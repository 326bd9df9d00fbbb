// The record of a sweep run through Slurm, <sweep dir>/slurm-sweep.json: the episode list, how
// each episode is run, and every job array submitted for it (the first one and each resume),
// with the episodes each array task runs. `arena sweep collect` and `resume` start from it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "episode/slurm_options.h"
#include "episode/sweep_spec.h"

namespace garcia::episode {

inline constexpr const char* kSlurmSweepFile = "slurm-sweep.json";  // in the sweep dir

// One `sbatch` of (part of) the sweep.
struct SlurmSubmission {
  std::string job_id;                      // the array's job id ("" until sbatch answered)
  std::string script;                      // the sbatch script, relative to the sweep dir
  std::vector<std::vector<int>> tasks;     // episode indices array task i runs, in turn
  std::map<int, std::string> task_states;  // final Slurm state seen per task ("TIMEOUT")
};

struct SlurmSweep {
  std::string arena_exe;                     // absolute path of the arena binary the tasks run
  std::vector<std::string> arena_args;       // global options before `run` ("--log-level warn")
  double episode_wall_limit_s = 900;         // an episode is killed after this long
  SlurmOptions options;                      // sbatch options of the first submission
  std::vector<SweepEpisode> episodes;        // in product order (scenario from <id>/scenario.json)
  std::vector<SlurmSubmission> submissions;  // in submission order
};

// Writes <dir>/slurm-sweep.json (through a temporary file, so a reader never sees half).
void write_slurm_sweep(const SlurmSweep& sweep, const std::string& dir);
// Reads it back; each episode's scenario from <dir>/<id>/scenario.json when it parses.
// Throws naming the file when it is missing or malformed.
SlurmSweep read_slurm_sweep(const std::string& dir);

}  // namespace garcia::episode
