// The sbatch script of one submission of a Slurm sweep, and the status file it writes for each
// episode. Array task i runs its slice of episodes in turn, each as `arena run` (the absolute
// path of the submitting binary) into the episode's directory, under `timeout` for the wall
// limit; around each run it writes <episode dir>/status.json, so that an episode whose task was
// lost (time limit, scancel, node failure) can be told apart from one that ran and failed.
#pragma once

#include <optional>
#include <string>

#include "episode/slurm_sweep_file.h"

namespace garcia::episode {

inline constexpr const char* kEpisodeStatusFile = "status.json";  // in each episode dir

// The script text for `sub` of `sweep` with `options`; `abs_dir` is the sweep directory as an
// absolute path (the tasks may start anywhere). Throws std::invalid_argument if a path cannot
// go into a #SBATCH line (whitespace, quotes, '%').
std::string slurm_script(const SlurmSweep& sweep, const SlurmSubmission& sub,
                         const SlurmOptions& options, const std::string& abs_dir);

// What an episode's status file says.
struct EpisodeStatus {
  enum class State { kStarted, kEnded, kInterrupted } state = State::kStarted;
  std::string task;         // the array task that ran it ("12_3")
  std::string host;         // where
  int exit_code = -1;       // kEnded: exit status of `arena run` (-1: a signal ended it)
  int signal = 0;           // kEnded: that signal (0: it exited)
  bool wall_limit = false;  // kEnded: killed after the wall-clock limit
};

// Reads <episode_dir>/status.json; nullopt when there is none or it does not parse (a task
// killed while writing it counts as no status).
std::optional<EpisodeStatus> read_episode_status(const std::string& episode_dir);

}  // namespace garcia::episode
