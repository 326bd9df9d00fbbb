// `arena controller` driven through a pipe on its stdin, against in-process robot agents on a
// real-time World, over real loopback sockets. Ports 21100-21101, addresses 127.0.6.x.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <regex>
#include <string>
#include <thread>

#include "agents/robot_agent.h"
#include "physics/world.h"

extern char** environ;

namespace garcia::agents {
namespace {

using namespace std::chrono_literals;

// A child process with its stdin and stdout on pipes.
class Child {
 public:
  explicit Child(std::vector<std::string> argv) {
    int in[2], out[2];
    EXPECT_EQ(::pipe(in), 0);
    EXPECT_EQ(::pipe(out), 0);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, in[0], 0);
    posix_spawn_file_actions_adddup2(&fa, out[1], 1);
    posix_spawn_file_actions_addclose(&fa, in[1]);
    posix_spawn_file_actions_addclose(&fa, out[0]);
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    EXPECT_EQ(posix_spawn(&pid_, args[0], &fa, nullptr, args.data(), environ), 0);
    posix_spawn_file_actions_destroy(&fa);
    ::close(in[0]);
    ::close(out[1]);
    to_ = in[1];
    from_ = out[0];
    ::fcntl(from_, F_SETFL, O_NONBLOCK);
  }
  ~Child() {
    if (to_ >= 0) ::close(to_);
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
    ::close(from_);
  }
  void send(const std::string& s) {
    ASSERT_EQ(::write(to_, s.data(), s.size()), static_cast<ssize_t>(s.size()));
  }
  // Reads until `re` matches the output read so far (from `from` on), or the timeout.
  bool wait_for(const std::regex& re, std::chrono::milliseconds timeout = 10s) {
    auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      if (std::regex_search(out_.substr(mark_), re)) return true;
      pollfd p{from_, POLLIN, 0};
      ::poll(&p, 1, 50);
      char buf[4096];
      ssize_t n = ::read(from_, buf, sizeof buf);
      if (n > 0) out_.append(buf, static_cast<size_t>(n));
    }
    return std::regex_search(out_.substr(mark_), re);
  }
  void mark() { mark_ = out_.size(); }  // later waits look only at newer output
  std::string since_mark() const { return out_.substr(mark_); }
  int wait_exit() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    waited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  int to_ = -1, from_ = -1;
  bool waited_ = false;
  std::string out_;
  size_t mark_ = 0;
};

TEST(HostConsole, ArenaControllerMenuDrivesAgentsToTheirTargets) {
  mju_user_warning = [](const char* msg) { ADD_FAILURE() << "MuJoCo warning: " << msg; };
  const std::uint16_t udp = 21100, tcp = 21101;
  LockstepGate::Options go;
  go.mode = ClockMode::kRealtime;
  go.rtf = 5;
  LockstepGate gate(go);
  net::InProcessDirectory dir(&gate);
  SceneSpec scene;
  scene.arena = "thesis-10x8";
  scene.models_dir = GARCIA_MODELS_DIR;
  scene.robots = {RobotPlacement{"r0", Cell{9, 1}, maps::kYawNorth, {}},
                  RobotPlacement{"r1", Cell{9, 5}, maps::kYawNorth, {}}};
  World world(build_scene(scene), WorldConfig{}, &gate);
  alloc::AllocatorRegistry registry;
  std::vector<std::unique_ptr<RobotAgent>> agents;
  for (int i = 0; i < 2; ++i) {
    AgentConfig a;
    a.address = "127.0.6." + std::to_string(10 + i);
    a.name = "r" + std::to_string(i);
    a.grid = world.grid();
    a.allocator = "hungarian";
    a.beacon_min_s = 0.5;
    a.beacon_max_s = 1.0;
    net::EndpointConfig e;
    e.udp_port = udp;
    e.tcp_port = tcp;
    agents.push_back(
        std::make_unique<RobotAgent>(a, e, net::EndpointServices{&dir, nullptr, nullptr}, registry,
                                     world.hardware(i), world.clock(), &gate, Rng(9 + i)));
    agents.back()->start();
  }
  std::atomic<bool> done{false};
  std::thread world_thread([&] { world.run_until([&] { return done.load(); }, 600); });

  Child c({std::string(GARCIA_BINARY_DIR) + "/arena", "--log-level", "warn", "controller",
           "--address", "127.0.6.2", "--udp-port", std::to_string(udp), "--tcp-port",
           std::to_string(tcp)});
  ASSERT_TRUE(c.wait_for(std::regex("Please select from above")));
  // Wait until both robots are known from their beacons ('l').
  bool known = false;
  for (int i = 0; i < 50 && !known; ++i) {
    c.mark();
    c.send("l\n");
    known = c.wait_for(std::regex("\\[\\[ 2 robot\\(s\\) known \\]\\]"), 500ms);
  }
  ASSERT_TRUE(known);
  ASSERT_TRUE(c.wait_for(std::regex("\\[1\\] IP: 127\\.0\\.6\\.1[01]")));
  std::smatch m;
  std::string listing = c.since_mark();
  ASSERT_TRUE(std::regex_search(listing, m, std::regex("\\[0\\] IP: (127\\.0\\.6\\.1[01])")));
  const bool r0_first = m[1] == "127.0.6.10";
  c.mark();
  c.send("b\n10\n8\n");
  ASSERT_TRUE(c.wait_for(std::regex("Broadcasting map 10x8")));
  // Robot locations in the order the host lists them, then two targets.
  std::string loc0 = "9\n1\nn\n", loc1 = "9\n5\nn\n";
  c.send("s\nr\n" + (r0_first ? loc0 + loc1 : loc1 + loc0) + "t\n3\n1\n5\n5\nd\nx\n");
  ASSERT_TRUE(c.wait_for(std::regex("sending targets to all robots\\.\\.\\.DONE")));
  c.mark();
  c.send("u\nbegin\n");
  ASSERT_TRUE(c.wait_for(std::regex("UDP MSG BEING BROADCAST")));
  // The robots decide and drive there (real time at 5x).
  auto end = std::chrono::steady_clock::now() + 60s;
  auto all_done = [&] {
    for (auto& a : agents) {
      if (a->result().decisions.empty() || a->phase() != AgentPhase::kIdle) return false;
    }
    return true;
  };
  while (!all_done() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(all_done());
  EXPECT_EQ(agents[0]->result().decisions[0].outcome, "arrived");
  EXPECT_EQ(agents[1]->result().decisions[0].outcome, "arrived");
  EXPECT_EQ(agents[0]->result().final_cell, (net::Cell{3, 1}));
  EXPECT_EQ(agents[1]->result().final_cell, (net::Cell{5, 5}));
  // The map shows the targets (a target wins its cell over the robot standing on it).
  std::this_thread::sleep_for(1500ms);  // > one beacon interval: the host has the new LOCs
  c.mark();
  c.send("m\n");
  ASSERT_TRUE(c.wait_for(std::regex("Map Size: 10 X 8[\\s\\S]*  3\\|  \\|t0\\|")));
  c.mark();
  c.send("a\nquit\n");
  ASSERT_TRUE(c.wait_for(std::regex("sending message to all known robots")));
  end = std::chrono::steady_clock::now() + 10s;
  while ((!agents[0]->finished() || !agents[1]->finished()) &&
         std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_TRUE(agents[0]->finished());
  EXPECT_TRUE(agents[1]->finished());
  c.send("x\n");
  EXPECT_EQ(c.wait_exit(), 0);
  done = true;
  world_thread.join();
  mju_user_warning = nullptr;
}

}  // namespace
}  // namespace garcia::agents
