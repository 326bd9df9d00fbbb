// The two Slurm commands a sweep needs, run as child processes: `sbatch --parsable` to submit
// a job array and `squeue` to see its tasks' states (accounting may be off, so no sacct).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace garcia::episode {

// What a child process printed and how it ended.
struct ProgramOutput {
  int exit_code = -1;  // -1: it did not exit normally (or could not start)
  std::string out;     // its stdout
  std::string err;     // its stderr (or why it could not start)
};

// Runs argv[0] (searched in PATH) with argv, stdin from /dev/null; never throws.
ProgramOutput run_program(const std::vector<std::string>& argv);

// Submits `script` with sbatch; returns the job id. Throws std::runtime_error with sbatch's
// own message when it refuses or is not installed.
std::string sbatch_submit(const std::string& script);

// The state of each task of array job `job_id` that squeue still knows ("PENDING", "RUNNING",
// "TIMEOUT", ...), by task index; empty once the controller forgot the job. nullopt if squeue
// failed (no controller, not installed): `error` says why.
std::optional<std::map<int, std::string>> squeue_task_states(const std::string& job_id,
                                                             std::string* error);

// A state in which a task may still run an episode (pending, running, suspended, requeued).
bool slurm_state_active(const std::string& state);

}  // namespace garcia::episode
