// Runs the episodes of a sweep as child processes of the arena binary itself (fork/exec of
// `arena run <scenario.json> --out <dir> --quiet`), at most `jobs` at a time. A failed episode
// (non-zero exit, crash, wall-clock overrun) is recorded with its reason; the sweep goes on.
// The row of an ended episode (episode_row) is shared with the Slurm backend.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "episode/sweep_spec.h"

namespace garcia::episode {

struct SweepRunOptions {
  std::string arena_exe;                // path of the arena binary to exec
  int jobs = 1;                         // parallel processes (>= 1)
  double episode_wall_limit_s = 900;    // kill an episode after this long on the wall clock
  std::vector<std::string> extra_args;  // global options put before `run` (e.g. --log-level)
};

// The outcome of one episode of the sweep.
struct SweepRow {
  SweepEpisode episode;   // what was run
  int exit_code = -1;     // exit status of the child (-1: did not exit normally)
  std::string reason;     // empty when it completed; else why not
  nlohmann::json result;  // its result.json (null if it wrote none)
};

// How an episode's `arena run` process ended, however it was run.
struct EpisodeEnd {
  int exit_code = -1;       // exit status (-1: it did not exit, see signal)
  int signal = 0;           // the signal that ended it (0: it exited)
  bool wall_limit = false;  // it was killed after the wall-clock limit
  double wall_limit_s = 0;  // that limit, for the reason
};

// The row of an episode that ended as `end`: its <dir>/result.json (if readable) and the
// reason it did not complete (the result's reason, else the last line of <dir>/log.txt, else
// the exit status or signal). `dir` is where its files are (normally its outputs.dir).
SweepRow episode_row(const SweepEpisode& e, const EpisodeEnd& end, const std::string& dir);

// Creates every episode's directory with its scenario.json and removes a stale result.json.
void write_episode_scenarios(const std::vector<SweepEpisode>& episodes);

// Called after each episode ends: (rows done so far, total).
using SweepProgress = std::function<void(const std::vector<SweepRow>& done, std::size_t total)>;

// Writes <dir>/scenario.json for every episode, runs them, returns rows in episode order.
std::vector<SweepRow> run_sweep(const std::vector<SweepEpisode>& episodes,
                                const SweepRunOptions& options, const SweepProgress& progress);

}  // namespace garcia::episode
