#include "netns_lab.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace realnet {
namespace {

// Run a shell command, capture its output; returns the exit status.
int capture(const std::string& command, std::string* output) {
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[512];
  std::string out;
  while (fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  if (output) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Delete namespaces "ga-*-<pid>-*" whose process is gone (a test killed by a timeout).
void remove_stale_labs() {
  std::string list;
  if (capture("ip netns list", &list) != 0) return;
  std::istringstream in(list);
  std::string line;
  while (std::getline(in, line)) {
    const std::string name = line.substr(0, line.find(' '));
    if (name.rfind("ga-", 0) != 0) continue;
    const auto last = name.rfind('-');
    const auto before = name.rfind('-', last - 1);
    if (last == std::string::npos || before == std::string::npos) continue;
    const std::string pid = name.substr(before + 1, last - before - 1);
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (std::filesystem::exists("/proc/" + pid)) continue;
    capture("ip netns del " + name, nullptr);
  }
}

}  // namespace

NetnsLab::NetnsLab(const std::string& tag, int subnet, std::string log_dir)
    : prefix_("ga-" + tag + "-" + std::to_string(getpid())),
      subnet_(subnet),
      log_dir_(std::move(log_dir)) {
  if (subnet < 0 || subnet > 255) throw std::invalid_argument("lab subnet octet outside 0..255");
  std::filesystem::remove_all(log_dir_);  // a fresh directory per run: no stale logs or results
  std::filesystem::create_directories(log_dir_);
  remove_stale_labs();
  const std::string br = prefix_ + "-br";
  std::string out;
  if (capture("ip netns add " + br, &out) != 0) {
    throw std::runtime_error(
        "cannot create a network namespace (`ip netns add " + br + "`: " + out +
        "). The real-network tests need root (CAP_SYS_ADMIN and CAP_NET_ADMIN) and iproute2, "
        "as CI runs them; run them as root, or in a container started with --privileged.");
  }
  namespaces_.push_back(br);
  ip("-n " + br + " link set lo up");
  ip("-n " + br + " link add br0 type bridge stp_state 0 forward_delay 0");
  ip("-n " + br + " link set br0 up");
}

NetnsLab::~NetnsLab() {
  for (LabProcess& p : processes_) {
    if (running(p)) stop(p);
  }
  for (auto it = namespaces_.rbegin(); it != namespaces_.rend(); ++it) {
    capture("ip netns del " + *it, nullptr);
  }
}

std::string NetnsLab::address(int host) const {
  return "10.77." + std::to_string(subnet_) + "." + std::to_string(host);
}

std::string NetnsLab::broadcast() const {
  return address(255);
}

void NetnsLab::ip(const std::string& args) const {
  std::string out;
  if (capture("ip " + args, &out) != 0) {
    throw std::runtime_error("`ip " + args + "` failed: " + out);
  }
}

void NetnsLab::add_node(const std::string& role, const std::vector<int>& hosts) {
  const std::string ns = prefix_ + "-" + role;
  const std::string br = namespaces_.front();
  const std::string veth = "v" + std::to_string(nodes_.size());
  ip("netns add " + ns);
  namespaces_.push_back(ns);
  nodes_[role] = ns;
  ip("-n " + ns + " link set lo up");
  ip("-n " + br + " link add " + veth + " type veth peer name eth0 netns " + ns);
  ip("-n " + br + " link set " + veth + " master br0 up");
  for (const int h : hosts) ip("-n " + ns + " addr add " + address(h) + "/24 brd + dev eth0");
  ip("-n " + ns + " link set eth0 up");
}

std::string NetnsLab::netns(const std::string& role) const {
  const auto it = nodes_.find(role);
  if (it == nodes_.end()) throw std::invalid_argument("no lab node '" + role + "'");
  return it->second;
}

LabProcess NetnsLab::spawn(const std::string& role, const std::string& name,
                           const std::vector<std::string>& argv) {
  LabProcess p;
  p.name = name;
  p.log_path = log_dir_ + "/" + name + ".log";
  std::vector<std::string> full = {"ip", "netns", "exec", netns(role)};
  full.insert(full.end(), argv.begin(), argv.end());
  std::vector<char*> args;
  for (std::string& s : full) args.push_back(s.data());
  args.push_back(nullptr);
  // Opened (and truncated) here, not in the child: when spawn() returns, the log holds only
  // this process's output, never an earlier one's.
  const int fd = open(p.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("open " + p.log_path + ": " + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) {
    close(fd);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    setpgid(0, 0);
    dup2(fd, 1);
    dup2(fd, 2);
    execvp(args[0], args.data());
    _exit(127);
  }
  close(fd);
  p.pid = pid;
  processes_.push_back(p);
  return p;
}

int NetnsLab::wait(LabProcess& p, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (true) {
    if (!running(p)) return exit_codes_[p.pid];
    if (std::chrono::steady_clock::now() >= until) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool NetnsLab::running(LabProcess& p) {
  if (exit_codes_.count(p.pid)) return false;
  int status = 0;
  const pid_t r = waitpid(p.pid, &status, WNOHANG);
  if (r == 0) return true;
  exit_codes_[p.pid] = r < 0                 ? -2
                       : WIFEXITED(status)   ? WEXITSTATUS(status)
                       : WIFSIGNALED(status) ? 128 + WTERMSIG(status)
                                             : -2;
  return false;
}

void NetnsLab::stop(LabProcess& p) {
  if (!running(p)) return;
  kill(p.pid, SIGTERM);
  if (wait(p, std::chrono::seconds(3)) == -1) {
    kill(p.pid, SIGKILL);
    wait(p, std::chrono::seconds(3));
  }
}

std::string NetnsLab::log(const LabProcess& p) const {
  std::ifstream in(p.log_path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void NetnsLab::within(const std::string& role, const std::function<void()>& fn) const {
  const std::string path = "/var/run/netns/" + netns(role);
  std::exception_ptr error;
  std::thread t([&] {
    try {
      const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0 || setns(fd, CLONE_NEWNET) != 0) {
        throw std::runtime_error("setns " + path + ": " + std::strerror(errno));
      }
      close(fd);
      fn();
    } catch (...) {
      error = std::current_exception();
    }
  });
  t.join();
  if (error) std::rethrow_exception(error);
}

int NetnsLab::sh(const std::string& role, const std::string& command) const {
  const std::string ns = role.empty() ? namespaces_.front() : netns(role);
  return capture("ip netns exec " + ns + " sh -c '" + command + "'", nullptr);
}

}  // namespace realnet
