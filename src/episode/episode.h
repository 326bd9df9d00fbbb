// One episode: the World (MuJoCo, lockstep or realtime through the clock gate), one RobotAgent
// thread per robot and the HostController, all over loopback UDP/TCP on the scenario's ports
// and addresses. The host announces MAP, LOC and TAR, then BEGIN; the robots decide and drive.
// The episode ends when every robot is idle after its decision, or at the time limit.
//
//   EpisodeRun run = run_episode(scenario, {});
//   write_episode_outputs(run, {});   // result.json, trajectories.csv, paths.png
//   return exit_code(run.result.outcome);
#pragma once

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "alloc/registry.h"
#include "episode/paths_image.h"
#include "episode/result.h"
#include "episode/scenario.h"
#include "episode/scenario_json.h"
#include "episode/trajectory_csv.h"

namespace garcia::episode {

// A progress report, for a terminal progress line.
struct EpisodeProgress {
  double sim_s = 0;   // simulated time so far
  double wall_s = 0;  // wall time so far
  int robots = 0;     // team size
  int decided = 0;    // robots that have decided
  int arrived = 0;    // robots idle after their decision
};

// A centralized allocator made in this process (a language binding's, a test's): the run
// registers it beside the built-ins, so the scenario may name it as it names a plugin's.
struct InProcessAllocator {
  std::string name;                        // what scenario.allocator.name says
  std::string description;                 // one line, for listings
  alloc::AllocatorRegistry::Factory make;  // one instance per robot and round
};

struct EpisodeOptions {
  std::string models_dir;  // empty: the default models directory
  // Called on the World thread about every `progress_every` of wall time (may be empty).
  std::function<void(const EpisodeProgress&)> on_progress;
  std::chrono::milliseconds progress_every{250};  // wall time between progress reports
  std::chrono::milliseconds watchdog{2000};       // lockstep gate watchdog (wall time)
  // Lockstep: a robot or host busy without progress this long ends the run "failed" (exit 5),
  // naming it; it is never forced past (that would change the result). 0: wait for ever.
  std::chrono::milliseconds stuck_after{120000};
  std::vector<InProcessAllocator> allocators;     // known to the checks and every robot
};

// Thrown by run_episode when a valid scenario could not run (outcome "failed", exit 5): a port
// held by another program, a World MuJoCo could not build, a thread that could not start. The
// message names the cause ("could not run: robot r0 (127.0.0.11): cannot listen on TCP ...").
class EpisodeFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What run_episode() produced: the result and the sampled ground-truth/odometry trajectories.
struct EpisodeRun {
  EpisodeResult result;                      // for result.json
  std::vector<TrajectorySample> trajectory;  // for trajectories.csv and paths.png
};

// Runs the scenario (checked first: check_scenario, check_against the built-in catalog plus the
// names of options.allocators, and check_network: throws std::invalid_argument naming the field
// or option, e.g. for an external host with the lockstep clock or a broadcast address that misses
// a robot). The scenario's network block says who hosts (network.host) and who may command the
// robots. Writes <outputs.dir>/messages.jsonl while it runs when outputs.messages. Raises the
// process's open-file limit when the team needs it (fd_budget.h). Throws std::runtime_error when
// that limit cannot hold the team; EpisodeFailed when the episode could not run (e.g. a port is
// taken: the message names the endpoint and the port).
EpisodeRun run_episode(const Scenario& scenario, const EpisodeOptions& options = {});
// The same for a scenario already checked against the built-in catalog of options.models_dir
// (apply_checked: `arena run`), which is not checked again.
EpisodeRun run_episode(const CheckedScenario& scenario, const EpisodeOptions& options = {});

// Writes result.json and, as the scenario's outputs ask, trajectories.csv and paths.png into
// the scenario's outputs.dir.
void write_episode_outputs(const EpisodeRun& run, const PathsImageOptions& image = {});

// (a mission: "completed: 3 robots, 12 targets, served 12 of 12 in 7 rounds, makespan ...")
// "completed: 3 robots, 4 targets, reached 3 of 3, agreement yes, valid yes, cost 7.21 m
// (optimal 7.21 m), 31.2 s sim in 0.9 s wall (34.7x), 145 messages, 0 collisions, 0 falls" --
// the line printed at the end of a run; agreement, valid and cost say "n/a" when not every
// robot decided.
std::string one_line_summary(const EpisodeResult& r);
// `reason` for a terminal: whole when it is at most `max_chars`, else its first "; "-separated
// clauses within that and "... and N more (the full reason is in result.json)".
std::string short_reason(const std::string& reason, std::size_t max_chars = 400);

}  // namespace garcia::episode
