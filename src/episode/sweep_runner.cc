#include "episode/sweep_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cassert>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "core/log.h"
#include "episode/records_json.h"
#include "episode/scenario_json.h"

namespace garcia::episode {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Running {
  std::size_t index = 0;                          // into episodes
  pid_t pid = -1;                                 // child
  std::chrono::steady_clock::time_point started;  // for the wall limit
  bool killed = false;                            // we sent SIGKILL (wall limit)
};

// Starts `arena [extra] run <dir>/scenario.json --out <dir> --quiet`, output to <dir>/log.txt.
pid_t spawn(const SweepRunOptions& o, const SweepEpisode& e) {
  const std::string dir = e.scenario.outputs.dir;
  const std::string scenario = (fs::path(dir) / "scenario.json").string();
  const std::string log = (fs::path(dir) / "log.txt").string();
  std::vector<std::string> args = {o.arena_exe};
  args.insert(args.end(), o.extra_args.begin(), o.extra_args.end());
  for (const char* a : {"run", scenario.c_str(), "--out", dir.c_str(), "--quiet"}) {
    args.emplace_back(a);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0)
    throw std::runtime_error("sweep: cannot create " + log + ": " + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log_fd);
    throw std::runtime_error(std::string("sweep: fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
    ::execv(argv[0], argv.data());
    const char msg[] = "sweep: exec of the arena binary failed\n";
    [[maybe_unused]] ssize_t w = ::write(STDERR_FILENO, msg, sizeof msg - 1);
    ::_exit(127);
  }
  ::close(log_fd);
  return pid;
}

// Last non-empty line of a text file (the child's error message), or "".
std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

EpisodeEnd end_of(int status, bool killed, double wall_limit) {
  EpisodeEnd end;
  end.wall_limit = killed;
  end.wall_limit_s = wall_limit;
  if (WIFEXITED(status)) {
    end.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    end.signal = WTERMSIG(status);
  }
  return end;
}

}  // namespace

SweepRow episode_row(const SweepEpisode& e, const EpisodeEnd& end, const std::string& dir) {
  SweepRow row;
  row.episode = e;
  const fs::path result = fs::path(dir) / "result.json";
  if (fs::exists(result)) {
    try {
      row.result = read_json_file(result.string(), "sweep");
    } catch (const std::exception&) {
      row.result = nullptr;  // a child killed while writing; its reason comes from the log
    }
  }
  if (end.wall_limit) {
    row.reason = "killed after the wall-clock limit of " + std::to_string(end.wall_limit_s) + " s";
  } else if (end.exit_code >= 0) {
    row.exit_code = end.exit_code;
    if (row.exit_code != 0) {
      if (row.result.is_object() && row.result.value("reason", std::string()) != "") {
        row.reason = row.result["reason"].get<std::string>();
      } else {
        row.reason = last_line((fs::path(dir) / "log.txt").string());
        if (row.reason.empty()) row.reason = "exit status " + std::to_string(row.exit_code);
      }
    }
  } else if (end.signal > 0) {
    row.reason = std::string("killed by signal ") + std::to_string(end.signal) + " (" +
                 ::strsignal(end.signal) + ")";
  } else {
    row.reason = "ended abnormally";
  }
  return row;
}

void write_episode_scenarios(const std::vector<SweepEpisode>& episodes) {
  for (const SweepEpisode& e : episodes) {
    fs::create_directories(e.scenario.outputs.dir);
    write_json_file((fs::path(e.scenario.outputs.dir) / "scenario.json").string(),
                    to_json(e.scenario));
    fs::remove(fs::path(e.scenario.outputs.dir) / "result.json");
  }
}

std::vector<SweepRow> run_sweep(const std::vector<SweepEpisode>& episodes,
                                const SweepRunOptions& options, const SweepProgress& progress) {
  assert(options.jobs >= 1);
  if (!fs::exists(options.arena_exe)) {
    throw std::runtime_error("sweep: arena binary not found at " + options.arena_exe);
  }
  write_episode_scenarios(episodes);
  std::vector<SweepRow> rows(episodes.size());
  std::vector<SweepRow> done;
  std::vector<Running> running;
  std::size_t next = 0;
  while (next < episodes.size() || !running.empty()) {
    while (next < episodes.size() && running.size() < static_cast<std::size_t>(options.jobs)) {
      running.push_back({next, spawn(options, episodes[next]), std::chrono::steady_clock::now()});
      ++next;
    }
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const pid_t r = ::waitpid(it->pid, &status, WNOHANG);
      if (r == it->pid) {
        const SweepEpisode& e = episodes[it->index];
        rows[it->index] = episode_row(e, end_of(status, it->killed, options.episode_wall_limit_s),
                                      e.scenario.outputs.dir);
        done.push_back(rows[it->index]);
        if (!rows[it->index].reason.empty()) {
          GARCIA_LOG(kWarn, "sweep") << episodes[it->index].id << ": " << rows[it->index].reason;
        }
        if (progress) progress(done, episodes.size());
        it = running.erase(it);
        reaped = true;
        continue;
      }
      const double age =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - it->started).count();
      if (!it->killed && age > options.episode_wall_limit_s) {
        ::kill(it->pid, SIGKILL);
        it->killed = true;
      }
      ++it;
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return rows;
}

}  // namespace garcia::episode
