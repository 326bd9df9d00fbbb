// A throw-away network of Linux network namespaces for the real-network tests (needs root).
// One bridge namespace holds a bridge; every node namespace ("host", "sim", "robot", ...) gets
// one veth into it, with the addresses given, on a /24 subnet of the lab's own. Nothing touches
// the machine's own namespace or interfaces. The destructor stops every process it started and
// deletes every namespace (and so every interface), also when a test fails; labs left behind by
// a killed test process are removed by the next lab.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace realnet {

// A process started inside a namespace.
struct LabProcess {
  pid_t pid = -1;        // the program's pid (`ip netns exec` execs it in place)
  std::string name;      // label for messages
  std::string log_path;  // its stdout and stderr
};

class NetnsLab {
 public:
  // `tag`: short test name (letters, digits, '-'); `subnet`: third octet of 10.77.<subnet>.0/24.
  // `log_dir` is emptied (made anew): nothing of an earlier run can be read as this run's.
  // Throws std::runtime_error with an explanation when namespaces cannot be made (not root,
  // no CAP_SYS_ADMIN, no iproute2, no veth/bridge support).
  NetnsLab(const std::string& tag, int subnet, std::string log_dir);
  ~NetnsLab();  // stop processes, delete namespaces
  NetnsLab(const NetnsLab&) = delete;
  NetnsLab& operator=(const NetnsLab&) = delete;

  std::string address(int host) const;  // "10.77.<subnet>.<host>"
  std::string broadcast() const;        // "10.77.<subnet>.255"
  // A node namespace `role` with these host numbers as addresses on its eth0 (first primary).
  void add_node(const std::string& role, const std::vector<int>& hosts);
  std::string netns(const std::string& role) const;  // the namespace's name

  const std::string& log_dir() const { return log_dir_; }  // logs and results of this run
  // Start argv inside `role`'s namespace; stdout and stderr go to <log_dir>/<name>.log, which
  // is created empty before spawn() returns.
  LabProcess spawn(const std::string& role, const std::string& name,
                   const std::vector<std::string>& argv);
  // Wait for the process to end; its exit code (128+signal if killed), or -1 on timeout.
  int wait(LabProcess& p, std::chrono::milliseconds timeout);
  bool running(LabProcess& p);                 // still alive (reaps it if it ended)
  void stop(LabProcess& p);                    // SIGTERM, then SIGKILL after 3 s
  std::string log(const LabProcess& p) const;  // its output so far
  // Run `fn` on a thread inside `role`'s namespace (sockets it makes live there).
  void within(const std::string& role, const std::function<void()>& fn) const;
  // Run a command (in `role`'s namespace, or the bridge's for "") and return its exit code.
  int sh(const std::string& role, const std::string& command) const;

 private:
  void ip(const std::string& args) const;     // `ip <args>`; throws with the output on failure
  std::string prefix_;                        // "ga-<tag>-<pid>"
  int subnet_;                                // third octet
  std::string log_dir_;                       // logs of spawned processes
  std::vector<std::string> namespaces_;       // created, in order (bridge first)
  std::map<std::string, std::string> nodes_;  // role -> namespace name
  std::vector<LabProcess> processes_;         // started, to stop at the end
  std::map<pid_t, int> exit_codes_;           // reaped processes
};

}  // namespace realnet
