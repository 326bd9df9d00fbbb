#include "episode/episode.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "agents/allocators/registry.h"
#include "agents/host_controller.h"
#include "agents/robot_agent.h"
#include "core/lockstep_gate.h"
#include "core/log.h"
#include "episode/assignment_cost.h"
#include "episode/catalog.h"
#include "episode/network_check.h"
#include "episode/result_json.h"
#include "episode/scenario_json.h"
#include "net/directory.h"
#include "net/tap.h"
#include "physics/scene_builder.h"
#include "physics/world.h"

namespace garcia::episode {

namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kAgentRngTag = 0x6167656e74ULL;  // "agent"
constexpr std::uint64_t kFaultTag = 0x6661756c74ULL;     // "fault"

net::Cell to_net(const Cell& c) {
  return net::Cell{c.row, c.col};
}

std::vector<Cell> cells_of(const std::vector<net::Cell>& cells) {
  std::vector<Cell> out;
  for (const net::Cell& c : cells) out.push_back(Cell{c.row, c.col});
  return out;
}

// The cell robot `robot` stood in at sim time `at_s` (the first sample from then on), or
// `fallback` when nothing was sampled.
Cell cell_at(const std::vector<garcia::TrajectorySample>& samples, const GridSpec& grid, int robot,
             double at_s, Cell fallback) {
  for (const garcia::TrajectorySample& t : samples) {
    if (t.robot == robot && to_seconds(t.time) >= at_s) return grid.cell_of(t.truth.x, t.truth.y);
  }
  return fallback;
}

net::Dir facing_of(const std::string& f) {
  const auto d = net::parse_dir(f);
  if (!d) throw std::invalid_argument("scenario: facing '" + f + "' is not a heading");
  return *d;
}

// Allocator parameters as the registry takes them (key=value strings).
alloc::Params to_params(const nlohmann::json& p) {
  alloc::Params out;
  for (auto it = p.begin(); it != p.end(); ++it) {
    out[it.key()] = it.value().is_string() ? it.value().get<std::string>() : it.value().dump();
  }
  return out;
}

const char* kind_name(BehaviorKind k) {
  switch (k) {
    case BehaviorKind::kMove:
      return "move";
    case BehaviorKind::kPivot:
      return "pivot";
    case BehaviorKind::kWheels:
      return "wheels";
  }
  return "move";
}

// Everything of one run that lives on the stack of run_episode, in construction order.
struct Rig {
  LockstepGate gate;
  std::unique_ptr<World> world;
  net::InProcessDirectory directory;
  std::unique_ptr<net::MessageTap> tap;
  alloc::AllocatorRegistry registry;
  std::unique_ptr<agents::HostController> host;
  std::vector<std::unique_ptr<agents::RobotAgent>> agents;

  explicit Rig(LockstepGate::Options o) : gate(o), directory(&gate) {}
  ~Rig() {
    // Threads first (they use the world's bodies and the gate), then the rest.
    gate.shutdown();
    for (auto& a : agents) a->stop();
    if (host) host->stop();
  }
};

// The whole assignment as one robot derived it, indexed by scenario robot index.
std::vector<TargetChoice> view_of(const agents::DecisionRecord& d,
                                  const std::vector<std::string>& addresses) {
  std::vector<TargetChoice> view(addresses.size());
  for (std::size_t row = 0; row < d.robots.size() && row < d.assignment.size(); ++row) {
    const auto it = std::find(addresses.begin(), addresses.end(), d.robots[row]);
    if (it == addresses.end()) continue;
    const int t = d.assignment[row];
    view[static_cast<std::size_t>(it - addresses.begin())] =
        t >= 0 ? TargetChoice(t) : std::nullopt;
  }
  return view;
}

std::string describe_sharing(const std::vector<TargetChoice>& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t k = i + 1; k < a.size(); ++k) {
      if (a[i] && a[k] && *a[i] == *a[k]) {
        return "assignment invalid: target " + std::to_string(*a[i]) + " held by robots " +
               std::to_string(i) + " and " + std::to_string(k);
      }
    }
  }
  return "";
}

}  // namespace

EpisodeRun run_episode(const Scenario& scenario, const EpisodeOptions& options) {
  const std::string models = options.models_dir.empty() ? default_models_dir() : options.models_dir;
  check_scenario(scenario);
  check_against(scenario, builtin_catalog(models));
  check_network(scenario);
  const Scenario& s = scenario;
  const HostOptions host = host_options(s.network);
  const bool external = host.external;
  const int n = static_cast<int>(s.robots.size());
  std::vector<std::string> addresses;
  for (int i = 0; i < n; ++i) addresses.push_back(robot_address(s.network, i));

  // Scene: the arena and the robots at their start cells and headings.
  SceneSpec spec;
  spec.arena = s.arena;
  spec.models_dir = models;
  for (int i = 0; i < n; ++i) {
    RobotPlacement p;
    p.name = "r" + std::to_string(i);
    p.cell = s.robots[static_cast<std::size_t>(i)].cell;
    yaw_of_direction(s.robots[static_cast<std::size_t>(i)].facing, &p.yaw);
    spec.robots.push_back(p);
  }

  LockstepGate::Options gate_options;
  gate_options.mode =
      s.clock.mode == ClockKind::kLockstep ? ClockMode::kLockstep : ClockMode::kRealtime;
  gate_options.rtf = s.clock.rtf;
  gate_options.watchdog = options.watchdog;
  Rig rig(gate_options);

  WorldConfig wc;
  wc.seed = s.seed;
  wc.trajectory_period = s.outputs.sample_period_s;
  rig.world = std::make_unique<World>(build_scene(spec), wc, &rig.gate);
  World& world = *rig.world;
  const GridSpec grid = world.grid();

  net::MessageTap::Options tap_options;
  if (s.outputs.messages) {
    fs::create_directories(s.outputs.dir);
    tap_options.jsonl_path = (fs::path(s.outputs.dir) / "messages.jsonl").string();
  }
  rig.tap = std::make_unique<net::MessageTap>(tap_options);
  net::EndpointServices services{&rig.directory, rig.tap.get(), &world.clock()};

  net::FaultConfig faults;
  faults.seed = hash_tuple({s.seed, kFaultTag});
  faults.all.udp_drop = s.network.loss;
  faults.all.tcp_drop = s.network.loss;
  auto endpoint = [&](const std::string& address) {
    net::EndpointConfig e;
    e.address = address;
    e.broadcast_address = s.network.broadcast;
    e.udp_port = static_cast<std::uint16_t>(s.network.udp_port);
    e.tcp_port = static_cast<std::uint16_t>(s.network.tcp_port);
    e.faults = faults;
    e.allow_control = host.allow_control;
    return e;
  };

  if (!external) {
    rig.host = std::make_unique<agents::HostController>(endpoint(s.network.host_address), services,
                                                        &world.clock(), &rig.gate);
  }
  const Rng root(s.seed);
  for (int i = 0; i < n; ++i) {
    agents::AgentConfig ac;
    ac.address = addresses[static_cast<std::size_t>(i)];
    ac.name = "r" + std::to_string(i);
    ac.grid = grid;
    ac.allocator = s.allocator.name;
    ac.allocator_params = to_params(s.allocator.params);
    ac.planner = s.planner;
    ac.expected_robots = external ? host.expected_robots : n;
    rig.agents.push_back(std::make_unique<agents::RobotAgent>(
        ac, endpoint(ac.address), services, rig.registry, world.hardware(i), world.clock(),
        &rig.gate, root.fork(hash_tuple({kAgentRngTag, static_cast<std::uint64_t>(i)}))));
  }

  agents::HostScript script;
  script.rows = grid.rows;
  script.cols = grid.cols;
  for (int i = 0; i < n; ++i) {
    const RobotSpec& r = s.robots[static_cast<std::size_t>(i)];
    script.robots.push_back(
        {addresses[static_cast<std::size_t>(i)], to_net(r.cell), facing_of(r.facing)});
  }
  for (const Cell& t : s.targets) script.targets.push_back(to_net(t));

  const auto wall_start = std::chrono::steady_clock::now();
  if (rig.host) rig.host->start();
  for (auto& a : rig.agents) a->start();
  if (rig.host) {
    rig.host->with_core([&](agents::HostCore& h, SimNanos now) { h.run_script(script, now); });
  }

  // Done = every robot idle after a decision (external host: every robot quit). Checked in the tick
  // callback, which runs after the gate saw every agent parked (lockstep), so the check does not
  // race the agents.
  bool done = false;
  auto last_report = wall_start;
  world.set_tick_callback([&](const World& w) {
    int decided = 0, arrived = 0, quit = 0;
    for (auto& a : rig.agents) {
      quit += a->finished() ? 1 : 0;
      const agents::AgentPhase ph = a->phase();
      if (ph == agents::AgentPhase::kIdle || ph == agents::AgentPhase::kMoving) {
        const agents::AgentResult r = a->result();
        if (!r.decisions.empty()) {
          ++decided;
          if (ph == agents::AgentPhase::kIdle) ++arrived;
        }
      }
    }
    done = external ? quit == n : arrived == n;
    if (options.on_progress) {
      const auto now = std::chrono::steady_clock::now();
      if (done || now - last_report >= options.progress_every) {
        last_report = now;
        options.on_progress({w.clock().now_s(),
                             std::chrono::duration<double>(now - wall_start).count(), n, decided,
                             arrived});
      }
    }
  });
  const bool completed = world.run_until([&] { return done; }, s.time_limit_s);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  world.set_tick_callback(nullptr);

  // Stop the threads before reading their results.
  rig.gate.shutdown();
  for (auto& a : rig.agents) a->stop();
  if (rig.host) rig.host->stop();
  rig.tap->flush();

  EpisodeRun run;
  EpisodeResult& res = run.result;
  res.scenario = s;
  res.sim_time_s = world.clock().now_s();
  res.wall_time_s = wall_s;
  res.rtf = wall_s > 0 ? res.sim_time_s / wall_s : 0;
  res.watchdog_fires = rig.gate.stats().watchdog_fires;

  std::vector<std::vector<TargetChoice>> views;
  double first_begin = -1, last_decided = -1, decide_wall = 0;
  int iterations = 0;
  for (int i = 0; i < n; ++i) {
    const agents::AgentResult ar = rig.agents[static_cast<std::size_t>(i)]->result();
    RobotOut ro;
    ro.index = i;
    ro.address = addresses[static_cast<std::size_t>(i)];
    ro.start = s.robots[static_cast<std::size_t>(i)].cell;
    ro.facing = s.robots[static_cast<std::size_t>(i)].facing;
    const Pose2 p = world.true_pose(i);
    ro.final_pose = {p.x, p.y, p.yaw};
    const Pose2 o = world.hardware(i).odometry();
    ro.final_odometry = {o.x, o.y, o.yaw};
    ro.path_length_m = world.path_length(i);
    if (!ar.decisions.empty()) {
      const agents::DecisionRecord& d = ar.decisions.back();
      if (d.own_target >= 0) {
        ro.target = d.own_target;
        const std::vector<Cell> targets = external ? cells_of(d.targets) : s.targets;
        if (static_cast<std::size_t>(d.own_target) < targets.size()) {
          ro.target_cell = targets[static_cast<std::size_t>(d.own_target)];
          const Point2 c = grid.cell_center(ro.target_cell->row, ro.target_cell->col);
          ro.distance_to_target_m = std::hypot(p.x - c.x, p.y - c.y);
        }
      }
      ro.view = view_of(d, addresses);
      views.push_back(ro.view);
      if (d.motion_end_s >= 0) ro.arrival_s = d.motion_end_s;
      for (const BehaviorResult& b : d.behaviours) {
        ro.behaviours.push_back({kind_name(b.kind), b.param, to_string(b.status),
                                 b.started >= 0 ? to_seconds(b.started) : -1.0,
                                 to_seconds(b.ended)});
      }
      if (d.begin_s >= 0 && (first_begin < 0 || d.begin_s < first_begin)) first_begin = d.begin_s;
      if (external) {
        // The host's LOC placed the robot: its start is where it stood at BEGIN, and the
        // targets are the host's TAR list (cost and paths.png use them).
        ro.start = cell_at(world.trajectory(), grid, i, d.begin_s, ro.start);
        if (res.scenario.targets != cells_of(d.targets) && !d.targets.empty()) {
          res.scenario.targets = cells_of(d.targets);
        }
        res.scenario.robots[static_cast<std::size_t>(i)].cell = ro.start;
      }
      last_decided = std::max(last_decided, d.decided_s);
      decide_wall = std::max(decide_wall, d.decide_wall_ms / 1000.0);
      iterations = std::max(iterations, d.iterations);
    }
    res.assignment.push_back(ro.target);
    res.robots.push_back(std::move(ro));
  }
  res.agreement =
      static_cast<int>(views.size()) == n &&
      std::all_of(views.begin(), views.end(), [&](const auto& v) { return v == views[0]; });
  res.valid = static_cast<int>(views.size()) == n && no_target_twice(res.assignment);
  res.decision.iterations = iterations;
  res.decision.sim_time_s =
      first_begin >= 0 && last_decided >= first_begin ? last_decided - first_begin : 0;
  res.decision.wall_time_s = decide_wall;
  res.cost = assignment_cost(res.scenario, grid, res.assignment);

  const net::TapCounters tc = rig.tap->counters();
  auto count = [&](const std::map<std::string, net::TapCount>& m, const char* k) {
    const auto it = m.find(k);
    return it == m.end() ? net::TapCount{} : it->second;
  };
  res.messages.total = count(tc.by_verdict, "sent").messages;
  res.messages.bytes = count(tc.by_verdict, "sent").bytes;
  res.messages.dropped = count(tc.by_verdict, "dropped").messages;
  res.messages.rejected = count(tc.by_verdict, "rejected").messages;
  for (const auto& [k, v] : tc.by_type) res.messages.by_type[k] = v.messages;
  for (const auto& [k, v] : tc.by_transport) res.messages.by_transport[k] = v.messages;

  for (const CollisionEvent& c : world.collisions()) {
    res.collisions.push_back({to_seconds(c.time), c.robot_name, c.other});
  }
  for (const FallEvent& f : world.falls()) res.falls.push_back({to_seconds(f.time), f.robot_name});

  for (const auto& t : world.trajectory()) {
    run.trajectory.push_back({to_seconds(t.time), t.robot, t.truth.x, t.truth.y, t.truth.yaw,
                              t.odometry.x, t.odometry.y, t.odometry.yaw});
  }

  if (!completed) {
    res.outcome = Outcome::kTimeLimit;
    int arrived = 0, quit = 0;
    for (const RobotOut& r : res.robots) arrived += r.arrival_s ? 1 : 0;
    for (auto& a : rig.agents) quit += a->result().quit ? 1 : 0;
    res.reason = "time limit of " + std::to_string(s.time_limit_s) + " s reached with " +
                 std::to_string(arrived) + " of " + std::to_string(n) +
                 " robots idle after a decision" +
                 (external ? ", " + std::to_string(quit) + " quit by the external host" : "");
  } else if (external && static_cast<int>(views.size()) < n) {
    res.outcome = Outcome::kNoAgreement;
    res.reason = "the external host sent QUIT before every robot decided (" +
                 std::to_string(views.size()) + " of " + std::to_string(n) + ")";
  } else if (!res.agreement) {
    res.outcome = Outcome::kNoAgreement;
    res.reason = "the robots derived different assignments (see robots[].view)";
  } else {
    res.outcome = Outcome::kCompleted;
    res.reason = describe_sharing(res.assignment);
    if (external) {
      res.reason = "ended by QUIT from the external host" +
                   (res.reason.empty() ? std::string() : "; " + res.reason);
    }
  }
  if (res.watchdog_fires > 0) {
    GARCIA_LOG(kWarn, "episode") << "the lockstep watchdog fired " << res.watchdog_fires
                                 << " times: this run may not be reproducible";
  }
  return run;
}

void write_episode_outputs(const EpisodeRun& run, const PathsImageOptions& image) {
  const Scenario& s = run.result.scenario;
  fs::create_directories(s.outputs.dir);
  write_result_json(run.result, s.outputs.dir);
  if (s.outputs.trajectories) write_trajectories_csv(run.trajectory, s.outputs.dir);
  if (s.outputs.image) {
    write_paths_png(s, run.trajectory, (fs::path(s.outputs.dir) / "paths.png").string(), image);
  }
}

std::string one_line_summary(const EpisodeResult& r) {
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "%s: %zu robots, %zu targets, agreement %s, valid %s, cost %.2f m (optimal %.2f m), "
      "%.1f s sim in %.2f s wall (%.1fx), %llu messages, %zu collisions, %zu falls",
      to_string(r.outcome), r.robots.size(), r.scenario.targets.size(), r.agreement ? "yes" : "no",
      r.valid ? "yes" : "no", r.cost.chosen_m, r.cost.optimal_m, r.sim_time_s, r.wall_time_s, r.rtf,
      static_cast<unsigned long long>(r.messages.total), r.collisions.size(), r.falls.size());
  std::string out = buf;
  if (!r.reason.empty()) out += " -- " + r.reason;
  return out;
}

}  // namespace garcia::episode
