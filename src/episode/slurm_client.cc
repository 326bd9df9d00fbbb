#include "episode/slurm_client.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace garcia::episode {

namespace {

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

// "3,5-7" -> {3,3}, {5,7}; a malformed part is skipped.
std::vector<std::pair<int, int>> parse_index_ranges(const std::string& list) {
  std::vector<std::pair<int, int>> out;
  std::istringstream in(list);
  std::string part;
  while (std::getline(in, part, ',')) {
    try {
      const auto dash = part.find('-');
      const int from = std::stoi(part.substr(0, dash));
      const int to = dash == std::string::npos ? from : std::stoi(part.substr(dash + 1));
      if (from >= 0 && to >= from && to - from <= 1000000) out.emplace_back(from, to);
    } catch (const std::exception&) {
    }
  }
  return out;
}

}  // namespace

ProgramOutput run_program(const std::vector<std::string>& argv) {
  ProgramOutput r;
  int out_pipe[2], err_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) {
    r.err = std::string("pipe: ") + std::strerror(errno);
    return r;
  }
  if (::pipe2(err_pipe, O_CLOEXEC) != 0) {
    r.err = std::string("pipe: ") + std::strerror(errno);
    ::close(out_pipe[0]);
    ::close(out_pipe[1]);
    return r;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&fa, err_pipe[1], STDERR_FILENO);
  std::vector<std::string> args = argv;
  std::vector<char*> cargv;
  for (auto& a : args) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = ::posix_spawnp(&pid, cargv[0], &fa, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  if (rc != 0) {
    ::close(out_pipe[0]);
    ::close(err_pipe[0]);
    r.err = "cannot run " + argv[0] + ": " + std::strerror(rc);
    return r;
  }
  // Read both pipes until both close, so that neither child stream can fill up and block it.
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  int open_fds = 2;
  while (open_fds > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      char buf[4096];
      const ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[i]->append(buf, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
  }
  for (const pollfd& f : fds) {
    if (f.fd >= 0) ::close(f.fd);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return r;
  }
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  return r;
}

std::string sbatch_submit(const std::string& script) {
  const ProgramOutput p = run_program({"sbatch", "--parsable", script});
  if (p.exit_code != 0) {
    throw std::runtime_error("sbatch " + script +
                             " failed: " + trim(p.err.empty() ? p.out : p.err));
  }
  // --parsable prints "<job id>" or "<job id>;<cluster>".
  const std::string line = trim(p.out);
  const std::string id = line.substr(0, line.find(';'));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw std::runtime_error("sbatch " + script + " printed '" + line +
                             "', not a job id (expected --parsable output)");
  }
  return id;
}

std::optional<std::map<int, std::string>> squeue_task_states(const std::string& job_id,
                                                             std::string* error) {
  // -r: one line per array task; -t all: finished ones too, while the controller keeps them.
  const ProgramOutput p = run_program(
      {"squeue", "--noheader", "--array", "--states=all", "--jobs=" + job_id, "--format=%i|%T"});
  if (p.exit_code != 0) {
    if (p.err.find("Invalid job id") != std::string::npos) return std::map<int, std::string>{};
    if (error != nullptr) *error = trim(p.err.empty() ? p.out : p.err);
    if (error != nullptr && error->empty()) *error = "squeue exited abnormally";
    return std::nullopt;
  }
  std::map<int, std::string> states;
  std::istringstream in(p.out);
  std::string line;
  const std::string prefix = job_id + "_";
  while (std::getline(in, line)) {
    line = trim(line);
    const auto bar = line.find('|');
    if (bar == std::string::npos || line.rfind(prefix, 0) != 0) continue;
    const std::string index = line.substr(prefix.size(), bar - prefix.size());
    const std::string state = line.substr(bar + 1);
    if (index.size() > 2 && index.front() == '[') {
      // --array lists tasks one by one, but a pending rest may still show as "12_[3,5-7%2]".
      for (const auto& [from, to] :
           parse_index_ranges(index.substr(1, index.find_first_of("%]") - 1))) {
        for (int t = from; t <= to; ++t) states[t] = state;
      }
      continue;
    }
    try {
      if (index.find_first_not_of("0123456789") == std::string::npos) {
        states[std::stoi(index)] = state;
      }
    } catch (const std::exception&) {
    }
  }
  return states;
}

bool slurm_state_active(const std::string& state) {
  static const std::set<std::string> kFinal = {
      "COMPLETED", "CANCELLED", "FAILED",        "TIMEOUT",      "NODE_FAIL", "PREEMPTED",
      "BOOT_FAIL", "DEADLINE",  "OUT_OF_MEMORY", "SPECIAL_EXIT", "REVOKED"};
  return kFinal.count(state) == 0;
}

}  // namespace garcia::episode
