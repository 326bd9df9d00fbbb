#include "episode/slurm_backend.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

#include "core/log.h"
#include "episode/slurm_client.h"
#include "episode/slurm_script.h"

namespace garcia::episode {

namespace fs = std::filesystem;

namespace {

// Where the latest submission put an episode.
struct Placement {
  int submission = -1;  // index into sweep.submissions; -1: never submitted
  int task = -1;        // array task index in it
};

std::vector<Placement> placements(const SlurmSweep& sweep) {
  std::vector<Placement> out(sweep.episodes.size());
  for (std::size_t s = 0; s < sweep.submissions.size(); ++s) {
    const auto& tasks = sweep.submissions[s].tasks;
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      for (int i : tasks[t]) out.at(i) = {static_cast<int>(s), static_cast<int>(t)};
    }
  }
  return out;
}

std::string task_name(const SlurmSubmission& sub, int task) {
  return sub.job_id + "_" + std::to_string(task);
}

std::string episode_dir(const std::string& dir, const SweepEpisode& e) {
  return (fs::path(dir) / e.id).string();
}

// The task states squeue knows now, per submission; final ones are also recorded in `sweep`
// (the controller forgets a job some minutes after it ends). Sets *changed when it recorded.
using LiveStates = std::map<int, std::map<int, std::string>>;  // submission -> task -> state

std::optional<LiveStates> query_states(SlurmSweep& sweep, bool* changed, std::string* error) {
  LiveStates live;
  for (std::size_t s = 0; s < sweep.submissions.size(); ++s) {
    SlurmSubmission& sub = sweep.submissions[s];
    if (sub.job_id.empty() || sub.task_states.size() == sub.tasks.size()) continue;
    const auto states = squeue_task_states(sub.job_id, error);
    if (!states) return std::nullopt;
    for (const auto& [task, state] : *states) {
      if (task < 0 || task >= static_cast<int>(sub.tasks.size())) continue;
      live[static_cast<int>(s)][task] = state;
      if (!slurm_state_active(state) && sub.task_states[task] != state) {
        sub.task_states[task] = state;
        *changed = true;
      }
    }
  }
  return live;
}

// The state of a task: live if squeue said, else the recorded final one, else "".
std::string state_of(const SlurmSweep& sweep, const std::optional<LiveStates>& live,
                     const Placement& p) {
  if (live) {
    if (auto s = live->find(p.submission); s != live->end()) {
      if (auto t = s->second.find(p.task); t != s->second.end()) return t->second;
    }
  }
  const auto& rec = sweep.submissions[p.submission].task_states;
  const auto it = rec.find(p.task);
  return it == rec.end() ? std::string() : it->second;
}

// Why a task ended, from its final state or, once squeue forgot it, from the line slurmstepd
// writes into the task's output ("*** JOB 12 ON node CANCELLED AT ... DUE TO TIME LIMIT ***").
std::string why_task_ended(const std::string& state, const std::string& out_file) {
  static const std::map<std::string, std::string> kStates = {
      {"TIMEOUT", "time limit"},
      {"CANCELLED", "cancelled"},
      {"NODE_FAIL", "node failure"},
      {"PREEMPTED", "preempted"},
      {"OUT_OF_MEMORY", "out of memory"},
      {"BOOT_FAIL", "node boot failure"},
      {"DEADLINE", "deadline"},
      {"FAILED", "the task failed"},
      {"COMPLETED", "the task completed without it: is the sweep directory shared?"}};
  if (auto it = kStates.find(state); it != kStates.end()) return it->second;
  std::ifstream in(out_file);
  if (!in) return state.empty() ? "no task output: time limit, node lost or scancel?" : state;
  std::string line, why;
  while (std::getline(in, line)) {
    if (line.find("DUE TO TIME LIMIT") != std::string::npos) return "time limit";
    if (line.find("DUE TO PREEMPTION") != std::string::npos) return "preempted";
    if (line.find("DUE TO NODE FAILURE") != std::string::npos) return "node failure";
    if (line.find("oom-kill") != std::string::npos) why = "out of memory";
    if (line.find(" CANCELLED AT ") != std::string::npos && why.empty()) why = "cancelled";
  }
  if (!why.empty()) return why;
  return state.empty() ? "time limit, node lost or scancel?" : state;
}

// An episode's row from its files and its task's state; *active: a live task may still run it.
SweepRow row_of(const SlurmSweep& sweep, const std::string& dir, const Placement& p,
                const std::optional<LiveStates>& live, std::size_t i, bool* active) {
  const SweepEpisode& e = sweep.episodes[i];
  *active = false;
  SweepRow row;
  row.episode = e;
  if (p.submission < 0) {
    row.reason = "not submitted to Slurm";
    return row;
  }
  const SlurmSubmission& sub = sweep.submissions[p.submission];
  if (sub.job_id.empty()) {
    row.reason = "not submitted to Slurm (sbatch failed on " + sub.script + ")";
    return row;
  }
  const std::string task = task_name(sub, p.task);
  auto status = read_episode_status(episode_dir(dir, e));
  if (status && status->task != task) status.reset();  // from an earlier submission
  if (status && status->state == EpisodeStatus::State::kEnded) {
    EpisodeEnd end;
    end.exit_code = status->exit_code;
    end.signal = status->signal;
    end.wall_limit = status->wall_limit;
    end.wall_limit_s = sweep.episode_wall_limit_s;
    return episode_row(e, end, episode_dir(dir, e));
  }
  const std::string state = state_of(sweep, live, p);
  if (!state.empty() && slurm_state_active(state)) {
    *active = true;
    row.reason = status ? "still running in array task " + task
                        : "not run yet: array task " + task + " is " + state;
    return row;
  }
  const std::string out = "slurm/task-" + task + ".out";
  const std::string why = why_task_ended(state, (fs::path(dir) / out).string());
  std::string lead;
  if (!status) {
    lead = "array task " + task + " ended before it ran this episode";
  } else if (status->state == EpisodeStatus::State::kInterrupted) {
    lead = "array task " + task + " was stopped (SIGTERM) while it ran this episode";
  } else {
    lead = "array task " + task + " ended while it ran this episode, without a result";
  }
  row.reason = lead + " (" + why + "; see " + out + ")";
  return row;
}

}  // namespace

SlurmSweep submit_slurm_sweep(SlurmSweep sweep, const std::string& dir) {
  if (sweep.episodes.empty()) throw std::invalid_argument("slurm sweep: no episodes");
  if (!fs::path(sweep.arena_exe).is_absolute() || !fs::exists(sweep.arena_exe)) {
    throw std::runtime_error("slurm sweep: the arena binary must be an existing absolute path: " +
                             sweep.arena_exe);
  }
  fs::create_directories(fs::path(dir) / "slurm");
  write_episode_scenarios(sweep.episodes);
  std::vector<int> all(sweep.episodes.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  write_slurm_sweep(sweep, dir);
  submit_slurm_episodes(sweep, dir, all, sweep.options);
  return sweep;
}

std::string submit_slurm_episodes(SlurmSweep& sweep, const std::string& dir,
                                  const std::vector<int>& indices, const SlurmOptions& options) {
  if (indices.empty()) throw std::invalid_argument("slurm sweep: nothing to submit");
  check_slurm_options(options, "slurm options: ");
  const std::size_t per = static_cast<std::size_t>(options.episodes_per_task);
  const std::size_t ntasks = (indices.size() + per - 1) / per;
  SlurmSubmission sub;
  sub.tasks.resize(ntasks);
  // Round robin, so that each task gets a mix of the axes (allocators differ in speed).
  for (std::size_t k = 0; k < indices.size(); ++k) sub.tasks[k % ntasks].push_back(indices[k]);
  sub.script = "slurm/submit-" + std::to_string(sweep.submissions.size() + 1) + ".sbatch";
  const fs::path abs_dir = fs::absolute(dir).lexically_normal();
  std::string abs = abs_dir.string();
  while (abs.size() > 1 && abs.back() == '/') abs.pop_back();
  const std::string text = slurm_script(sweep, sub, options, abs);
  fs::create_directories(abs_dir / "slurm");
  const fs::path script = abs_dir / sub.script;
  {
    std::ofstream f(script);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + script.string());
  }
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  for (int i : indices) {  // a new task writes them afresh; stale ones would mislead collect
    std::error_code ec;
    fs::remove(fs::path(dir) / sweep.episodes[i].id / kEpisodeStatusFile, ec);
    fs::remove(fs::path(dir) / sweep.episodes[i].id / "result.json", ec);
  }
  sweep.submissions.push_back(sub);
  write_slurm_sweep(sweep, dir);  // recorded before sbatch: a failed sbatch is a known state
  sweep.submissions.back().job_id = sbatch_submit(script.string());
  write_slurm_sweep(sweep, dir);
  GARCIA_LOG(kDebug, "sweep") << "submitted " << indices.size() << " episodes as job array "
                             << sweep.submissions.back().job_id << " (" << ntasks << " tasks)";
  return sweep.submissions.back().job_id;
}

void wait_slurm_sweep(SlurmSweep& sweep, const std::string& dir, std::chrono::milliseconds poll,
                      const SlurmProgress& progress, std::chrono::seconds give_up) {
  std::optional<std::chrono::steady_clock::time_point> failing_since;
  for (;;) {
    bool changed = false;
    std::string error;
    const auto live = query_states(sweep, &changed, &error);
    if (changed) write_slurm_sweep(sweep, dir);
    if (!live) {
      const auto now = std::chrono::steady_clock::now();
      if (!failing_since) failing_since = now;
      if (now - *failing_since > give_up) {
        throw std::runtime_error("squeue keeps failing (" + error +
                                 "); the job arrays may still run: `arena sweep collect " + dir +
                                 "` later");
      }
      GARCIA_LOG(kWarn, "sweep") << "squeue failed: " << error << "; trying again";
    } else {
      failing_since.reset();
    }
    std::size_t active = 0;
    if (live) {
      for (const auto& [s, tasks] : *live) {
        for (const auto& [t, state] : tasks) active += slurm_state_active(state) ? 1 : 0;
      }
    }
    if (progress) {
      const auto where = placements(sweep);
      std::size_t ended = 0;
      for (std::size_t i = 0; i < sweep.episodes.size(); ++i) {
        if (where[i].submission < 0) continue;
        const auto st = read_episode_status(episode_dir(dir, sweep.episodes[i]));
        const auto& sub = sweep.submissions[where[i].submission];
        if (st && st->task == task_name(sub, where[i].task) &&
            st->state != EpisodeStatus::State::kStarted) {
          ++ended;
        }
      }
      progress(ended, sweep.episodes.size(), active);
    }
    if (live && active == 0) return;
    std::this_thread::sleep_for(poll);
  }
}

std::vector<SweepRow> collect_slurm_sweep(SlurmSweep& sweep, const std::string& dir,
                                          std::vector<bool>* active) {
  bool changed = false;
  std::string error;
  const auto live = query_states(sweep, &changed, &error);
  if (!live) {
    GARCIA_LOG(kWarn, "sweep") << "squeue failed (" << error
                               << "); reasons come from the recorded task states and outputs";
  }
  if (changed) write_slurm_sweep(sweep, dir);
  const auto where = placements(sweep);
  std::vector<SweepRow> rows;
  std::size_t active_rows = 0;
  for (std::size_t i = 0; i < sweep.episodes.size(); ++i) {
    bool a = false;
    rows.push_back(row_of(sweep, dir, where[i], live, i, &a));
    if (active != nullptr) active->push_back(a);
    active_rows += a ? 1 : 0;
  }
  if (active_rows > 0) {
    GARCIA_LOG(kWarn, "sweep") << active_rows
                               << " episodes are still queued or running; collect again later";
  }
  return rows;
}

std::vector<int> slurm_episodes_to_resume(SlurmSweep& sweep, const std::string& dir) {
  std::vector<bool> active;
  const auto rows = collect_slurm_sweep(sweep, dir, &active);
  std::vector<int> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    // An episode with a result (completed or not) keeps it; a live task may still run one.
    if (!rows[i].result.is_object() && !active[i]) out.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace garcia::episode
