#include "alloc/plugin_process.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

#include "alloc/plugin_worker.h"

extern char** environ;

namespace garcia::alloc {

namespace {

constexpr const char* kWorkerEnv = "GARCIA_ALLOC_PLUGIN_WORKER";  // "<fd>:<host pid>"
constexpr int kWorkerFd = 3;                                      // the channel in the worker

// Runs before main() in every program that links the plugin host, so that the program itself
// can serve as a worker when no garcia-plugin-worker sits beside it.
struct WorkerHook {
  WorkerHook() { serve_as_plugin_worker_if_asked(); }
};
const WorkerHook worker_hook;

// "<dir>/garcia-plugin-worker" when that is an executable, else "".
std::string helper_in_dir_of(const std::string& file) {
  const std::size_t slash = file.rfind('/');
  if (slash == std::string::npos) return "";
  const std::string helper = file.substr(0, slash + 1) + "garcia-plugin-worker";
  return ::access(helper.c_str(), X_OK) == 0 ? helper : "";
}

// The program a worker runs: garcia-plugin-worker beside this program, else beside the shared
// library holding this code (a language binding loaded into an interpreter), else this program.
std::string worker_program() {
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    const std::string helper = helper_in_dir_of(std::string(self, static_cast<std::size_t>(n)));
    if (!helper.empty()) return helper;
  }
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&helper_in_dir_of), &info) != 0 && info.dli_fname) {
    const std::string helper = helper_in_dir_of(info.dli_fname);
    if (!helper.empty()) return helper;
  }
  return "/proc/self/exe";
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

void serve_as_plugin_worker_if_asked() {
  const char* v = std::getenv(kWorkerEnv);
  if (v == nullptr) return;
  char* end = nullptr;
  const long fd = std::strtol(v, &end, 10);
  if (end == v || *end != ':' || fd != kWorkerFd) ::_exit(2);  // not set by the host
  const long host = std::strtol(end + 1, nullptr, 10);
  ::unsetenv(kWorkerEnv);  // not for the plugin's own children
  // Ends this worker when the host dies, even while plugin code is stuck in a loop.
  std::thread([host] {
    for (;;) {
      if (::getppid() != static_cast<pid_t>(host)) ::_exit(3);
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }).detach();
  ::_exit(serve_plugin_worker(static_cast<int>(fd)));
}

std::string describe_exit(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* abbrev = sigabbrev_np(sig);
    return "crashed (signal " + std::to_string(sig) + ", SIG" + (abbrev ? abbrev : "?") + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "stopped";
}

PluginProcess::PluginProcess(std::string who, double timeout_s)
    : who_(std::move(who)), timeout_s_(timeout_s) {
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw std::runtime_error(who_ + ": cannot make a channel: " + std::strerror(errno));
  // dup2 onto the same number would keep close-on-exec: keep the child's end off kWorkerFd.
  if (sv[1] == kWorkerFd) {
    const int moved = ::fcntl(sv[1], F_DUPFD_CLOEXEC, kWorkerFd + 1);
    ::close(sv[1]);
    sv[1] = moved;
  }
  // Everything the child needs is built before the spawn (no allocation after it).
  std::vector<std::string> env_store;
  const std::string prefix = std::string(kWorkerEnv) + "=";
  for (char** e = environ; e && *e; ++e)
    if (std::strncmp(*e, prefix.c_str(), prefix.size()) != 0) env_store.emplace_back(*e);
  env_store.push_back(prefix + std::to_string(kWorkerFd) + ":" + std::to_string(::getpid()));
  std::vector<char*> envp;
  for (std::string& s : env_store) envp.push_back(s.data());
  envp.push_back(nullptr);
  char arg0[] = "garcia-plugin-worker";
  char* argv[] = {arg0, nullptr};

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, sv[1], kWorkerFd);
  posix_spawn_file_actions_addclosefrom_np(&fa, kWorkerFd + 1);  // no sockets of the host
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &all);  // a fault in plugin code kills the worker
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const std::string program = worker_program();
  const int rc = ::posix_spawn(&pid_, program.c_str(), &fa, &attr, argv, envp.data());
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  ::close(sv[1]);
  if (rc != 0) {
    ::close(sv[0]);
    pid_ = -1;
    throw std::runtime_error(who_ + ": cannot start a worker process: " + std::strerror(rc));
  }
  fd_ = sv[0];
}

PluginProcess::~PluginProcess() {
  if (fd_ >= 0) ::close(fd_);  // the worker reads end of file, destroys its instance, exits
  reap(1.0);
}

void PluginProcess::reap(double grace_s) {
  if (pid_ < 0) return;
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  for (;;) {
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_ || (r < 0 && errno != EINTR)) break;
    if (seconds_since(t0) > grace_s) {
      ::kill(pid_, SIGKILL);
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  pid_ = -1;
}

std::string PluginProcess::why_gone(const char* function) {
  // The channel closed: the worker has died or is about to; wait briefly for its status.
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  pid_t r = 0;
  while ((r = ::waitpid(pid_, &status, WNOHANG)) == 0 && seconds_since(t0) < 2.0)
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  if (r != pid_) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return std::string("closed its channel in ") + function + " (killed)";
  }
  pid_ = -1;
  return describe_exit(status) + " in " + function;
}

void PluginProcess::fail(const std::string& what) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  reap(0.0);
  gone_ = what;
  throw std::runtime_error(who_ + " " + what);
}

channel::Reader PluginProcess::call(const char* function, const channel::Writer& request) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!gone_.empty())
    throw std::runtime_error(who_ + " is gone (it " + gone_ + "); no further calls");
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeout_s_));
  channel::Io io = channel::write_frame_until(fd_, request.bytes(), deadline);
  std::string reply;
  if (io == channel::Io::kOk) io = channel::read_frame_until(fd_, &reply, deadline);
  if (io == channel::Io::kTimeout) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", timeout_s_);
    fail(std::string("did not return from ") + function + " within " + limit +
         " s (the plugin_timeout_s limit); its worker was killed");
  }
  if (io == channel::Io::kClosed) {
    const std::string why = why_gone(function);
    fail(why);
  }
  return channel::Reader(std::move(reply));
}

}  // namespace garcia::alloc
