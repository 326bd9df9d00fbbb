// A whole team over real loopback sockets: a MuJoCo World with N Garcias, the lockstep gate,
// one RobotAgent thread per robot and a scripted HostController, all in-process. The test
// thread runs the World. Fails the test on any MuJoCo warning.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "agents/host_controller.h"
#include "agents/robot_agent.h"
#include "physics/world.h"

namespace garcia::agents::testing {

inline std::vector<std::string>& mujoco_warnings() {
  static std::vector<std::string> w;
  return w;
}
inline std::mutex& mujoco_warnings_mutex() {
  static std::mutex mu;
  return mu;
}

// What a loopback team test sets up.
struct TeamSpec {
  int block = 1;                      // addresses 127.0.<block>.x: host .2, robot i .(10+i)
  std::uint16_t udp_port = 0;         // distinct per TEST
  std::uint16_t tcp_port = 0;         // distinct per TEST
  std::vector<net::Cell> starts;      // one per robot (facing North)
  std::vector<net::Cell> targets;     // the host's TAR
  AgentConfig agent;                  // shared agent settings (address/name filled in)
  double udp_drop = 0;                // fault injection at every receiver
  bool control_over_tcp_too = false;  // the host's MAP and BEGIN also by TCP
  std::vector<std::string> silent;    // extra addresses that only beacon (never answer)
  std::function<void(alloc::AllocatorRegistry&)> registry_setup;  // e.g. add a test allocator
};

class LoopbackTeam {
 public:
  explicit LoopbackTeam(const TeamSpec& spec);
  ~LoopbackTeam();
  // Runs the World until every agent has finished a decision and is idle (or max_s sim).
  bool run_round(double max_s);
  void quit_all();                        // host: QUIT by UDP and by TCP to each
  bool run_until_finished(double max_s);  // until every agent thread has ended
  World& world() { return *world_; }
  std::vector<std::unique_ptr<RobotAgent>>& agents() { return agents_; }
  HostController& host() { return *host_; }
  std::string robot_address(int i) const;  // 127.0.<block>.(10+i)
  LockstepGate& gate() { return *gate_; }

 private:
  TeamSpec spec_;
  std::unique_ptr<LockstepGate> gate_;
  std::unique_ptr<net::InProcessDirectory> directory_;
  std::unique_ptr<World> world_;
  alloc::AllocatorRegistry registry_;
  std::vector<std::unique_ptr<RobotAgent>> agents_;
  std::unique_ptr<HostController> host_;
  std::vector<std::unique_ptr<net::Endpoint>> silent_;
  SimNanos next_silent_beacon_ = 0;
};

}  // namespace garcia::agents::testing
