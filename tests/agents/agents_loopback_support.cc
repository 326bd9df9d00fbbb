#include "agents_loopback_support.h"

#include <algorithm>

#include "core/rng.h"
#include "../test_watchdog.h"

namespace garcia::agents::testing {

LoopbackTeam::LoopbackTeam(const TeamSpec& spec) : spec_(spec) {
  LockstepGate::Options go;
  go.watchdog = kTestWatchdog;  // a loaded machine must not force a tick
  gate_ = std::make_unique<LockstepGate>(go);
  directory_ = std::make_unique<net::InProcessDirectory>(gate_.get());
  SceneSpec scene;
  scene.arena = "thesis-10x8";
  scene.models_dir = GARCIA_MODELS_DIR;
  for (size_t i = 0; i < spec.starts.size(); ++i) {
    RobotPlacement p;
    p.name = "r" + std::to_string(i);
    p.cell = Cell{spec.starts[i].row, spec.starts[i].col};
    scene.robots.push_back(p);
  }
  world_ = std::make_unique<World>(build_scene(scene), WorldConfig{}, gate_.get());
  net::EndpointServices services{directory_.get(), nullptr, &world_->clock()};
  if (spec.registry_setup) spec.registry_setup(registry_);
  for (size_t i = 0; i < spec.starts.size(); ++i) {
    AgentConfig a = spec.agent;
    a.address = robot_address(static_cast<int>(i));
    a.name = "r" + std::to_string(i);
    a.grid = world_->grid();
    net::EndpointConfig e;
    e.broadcast_address = "127.255.255.255";
    e.udp_port = spec.udp_port;
    e.tcp_port = spec.tcp_port;
    e.faults.seed = 77;
    e.faults.all.udp_drop = spec.udp_drop;
    agents_.push_back(std::make_unique<RobotAgent>(a, e, services, registry_,
                                                   world_->hardware(static_cast<int>(i)),
                                                   world_->clock(), gate_.get(), Rng(500 + i)));
  }
  net::EndpointConfig he;
  he.address = "127.0." + std::to_string(spec.block) + ".2";
  he.broadcast_address = "127.255.255.255";
  he.udp_port = spec.udp_port;
  he.tcp_port = spec.tcp_port;
  he.faults.seed = 78;
  he.faults.all.udp_drop = spec.udp_drop;
  host_ = std::make_unique<HostController>(he, services, &world_->clock(), gate_.get());
  for (const auto& s : spec.silent) {
    net::EndpointConfig se;
    se.address = s;
    se.broadcast_address = "127.255.255.255";
    se.udp_port = spec.udp_port;
    se.tcp_port = spec.tcp_port;
    se.open_tcp = false;  // never answers: queries to it are refused
    silent_.push_back(std::make_unique<net::Endpoint>(se));  // not in the directory: external
  }
  HostScript script;
  for (size_t i = 0; i < spec.starts.size(); ++i) {
    script.robots.push_back({robot_address(static_cast<int>(i)), spec.starts[i], net::Dir::kN});
  }
  script.targets = spec.targets;
  script.control_over_tcp_too = spec.control_over_tcp_too;
  host_->with_core([&](HostCore& h, SimNanos now) { h.run_script(script, now); });
  // Silent robots beacon (with a location) twice a simulated second, from the World thread.
  world_->set_tick_callback([this](const World& w) {
    if (silent_.empty() || w.clock().now() < next_silent_beacon_) return;
    next_silent_beacon_ = w.clock().now() + kNanosPerSecond / 2;
    for (auto& e : silent_) {
      e->broadcast(net::Beacon{net::ControlLoc{{0, 0}, net::Dir::kN}});
      (void)e->drain(w.clock().now());  // discard what reaches it
    }
  });
  {
    std::lock_guard<std::mutex> lock(mujoco_warnings_mutex());
    mujoco_warnings().clear();
    mju_user_warning = [](const char* msg) {
      std::lock_guard<std::mutex> l(mujoco_warnings_mutex());
      mujoco_warnings().push_back(msg);
    };
  }
  for (auto& a : agents_) a->start();
  host_->start();
}

LoopbackTeam::~LoopbackTeam() {
  gate_->shutdown();
  for (auto& a : agents_) a->stop();
  host_->stop();
  std::lock_guard<std::mutex> lock(mujoco_warnings_mutex());
  for (const auto& w : mujoco_warnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
  mju_user_warning = nullptr;
}

std::string LoopbackTeam::robot_address(int i) const {
  return "127.0." + std::to_string(spec_.block) + "." + std::to_string(10 + i);
}

bool LoopbackTeam::run_round(double max_s) {
  return world_->run_until(
      [&] {
        return std::all_of(agents_.begin(), agents_.end(), [](const auto& a) {
          AgentResult r = a->result();
          return !r.decisions.empty() && a->phase() == AgentPhase::kIdle;
        });
      },
      max_s);
}

void LoopbackTeam::quit_all() {
  host_->with_core([](HostCore& h, SimNanos) {
    h.broadcast(net::ControlQuit{});
    h.send_tcp_all(net::ControlQuit{});
  });
}

bool LoopbackTeam::run_until_finished(double max_s) {
  return world_->run_until(
      [&] {
        return std::all_of(agents_.begin(), agents_.end(),
                           [](const auto& a) { return a->finished(); });
      },
      max_s);
}

}  // namespace garcia::agents::testing
