// One plugin worker process (plugin_worker.h) seen from the host: started with
// GARCIA_ALLOC_PLUGIN_WORKER set by executing garcia-plugin-worker when it sits beside this
// program or beside the shared library holding this code (the Python module), else this
// program again (/proc/self/exe), so that plugin code never runs in the host.
// Every call has a wall-clock limit; a worker that dies (signal, exit) or misses
// the limit (then it is killed) turns the call into a std::runtime_error saying which. After
// such an error the worker is gone and every later call throws too. One call at a time.
#pragma once

#include <sys/types.h>

#include <mutex>
#include <string>

#include "alloc/plugin_channel.h"

namespace garcia::alloc {

constexpr double kDefaultPluginTimeoutS = 30.0;  // per call, unless plugin_timeout_s says

class PluginProcess {
 public:
  // Starts a worker. `who` names the plugin in messages, e.g. "allocator plugin 'x' (p.so)".
  // Throws std::runtime_error if the process cannot be started.
  PluginProcess(std::string who, double timeout_s);
  ~PluginProcess();  // closes the channel; the worker exits (is killed if it lingers)
  PluginProcess(const PluginProcess&) = delete;
  PluginProcess& operator=(const PluginProcess&) = delete;

  // Sends `request` and returns the reply. `function` names the plugin function for messages
  // ("solve()"). Throws std::runtime_error on a crash, a timeout or a broken channel.
  channel::Reader call(const char* function, const channel::Writer& request);
  const std::string& who() const { return who_; }
  void set_who(std::string who) { who_ = std::move(who); }  // once the plugin's name is known
  double timeout_s() const { return timeout_s_; }

 private:
  [[noreturn]] void fail(const std::string& what);  // reaps/kills, then throws
  std::string why_gone(const char* function);       // "crashed (signal 11, SIGSEGV) in f"
  void reap(double grace_s);                        // waits, killing after the grace

  std::string who_;   // for messages
  double timeout_s_;  // per call
  pid_t pid_ = -1;    // the worker, -1 once reaped
  int fd_ = -1;       // our end of the socketpair, -1 once closed
  std::string gone_;  // why the worker is gone ("" while alive)
  std::mutex mu_;     // one call at a time
};

// In a process started as a worker (GARCIA_ALLOC_PLUGIN_WORKER set): serves the channel and
// exits. Otherwise returns. Runs before main() in every program linking this file.
void serve_as_plugin_worker_if_asked();

// Whether a status from waitpid() describes a crash, as "crashed (signal 11, SIGSEGV)" or
// "exited with status 3".
std::string describe_exit(int status);

}  // namespace garcia::alloc
