#include "episode/episode_rig.h"
#include "episode/robot_assembly.h"

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "agents/agent_rng.h"
#include "core/rng.h"
#include "episode/arena_occupancy.h"
#include "episode/event_effects.h"
#include "episode/mission_json.h"
#include "episode/scenario_json.h"
#include "episode/scene_spec.h"
#include "physics/scene_builder.h"

namespace garcia::episode {

namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kFaultTag = 0x6661756c74ULL;  // "fault"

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

// f(), with a std::runtime_error it throws (a port another program holds, a model MuJoCo
// cannot compile) rethrown as EpisodeFailed naming `what`; a bad scenario stays
// std::invalid_argument.
template <typename F>
auto could_not_run(const std::string& what, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw EpisodeFailed("could not run: " + what + ": " + e.what());
  }
}

LockstepGate::Options gate_options(const Scenario& s, const EpisodeOptions& options) {
  LockstepGate::Options o;
  o.mode = s.clock.mode;
  o.rtf = s.clock.rtf;
  o.watchdog = options.watchdog;
  o.stuck_after = options.stuck_after;
  return o;
}

// Robot i's configuration: its address and name, the run's allocator, planner and costs, and
// what the scenario's mission asks of it.
agents::AgentConfig agent_config(const Scenario& s, int i, const std::vector<std::string>& addresses,
                                 const maps::GridSpec& grid, const HostOptions& host) {
  const int n = static_cast<int>(s.robots.size());
  const bool replans = s.mission.replan != Replan::kNone;
  agents::AgentConfig ac;
  ac.address = addresses[static_cast<std::size_t>(i)];
  ac.name = "r" + std::to_string(i);
  ac.grid = grid;
  ac.allocator = s.allocator.name;
  ac.allocator_params = to_params(s.allocator.params);
  ac.planner = s.planner;
  ac.costs = s.allocator.costs;
  ac.expected_robots = host.external ? host.expected_robots : n;
  ac.vfc = s.radio.vfc;
  if (is_mission(s)) {
    ac.answer_timeout_s = s.mission.silence_timeout_s;
    ac.drop_silent_s = s.mission.silence_timeout_s;  // a failed robot leaves the team
  }
  // Rounds of a mission may repeat a TAR (nothing was served): every BEGIN decides again.
  if (replans) ac.repeat_begin_window_s = 0;
  // A mission that replans drives routes (several tasks per robot), each task held for its
  // service; an autonomous one also starts its rounds itself (DONE / IDLE, no BEGIN).
  ac.mission = s.mission.replan == Replan::kAutonomous ? agents::MissionPolicy::kAutonomous
               : replans                               ? agents::MissionPolicy::kRoutes
                                                       : agents::MissionPolicy::kSingle;
  for (std::size_t j = 0; replans && j < s.targets.size(); ++j) {
    ac.task_service.push_back(agents::TaskService{net::Cell{s.targets[j].row, s.targets[j].col},
                                                  timing_of(s, j).service_s});
  }
  return ac;
}

// The endpoint of `address`: the scenario's ports and broadcast, its loss, CONTROL allow-list
// and control auth.
net::EndpointConfig endpoint_config(const Scenario& s, const HostOptions& host,
                                    const net::FaultConfig& faults, const std::string& address) {
  net::EndpointConfig e;
  e.address = address;
  e.broadcast_address = s.network.broadcast;
  e.udp_port = static_cast<std::uint16_t>(s.network.udp_port);
  e.tcp_port = static_cast<std::uint16_t>(s.network.tcp_port);
  e.faults = faults;
  e.allow_control = host.allow_control;
  e.auth = host.auth;
  return e;
}

}  // namespace

Rig::Rig(const Scenario& s, const EpisodeOptions& options, const std::string& models_dir)
    : gate(gate_options(s, options)),
      directory(&gate),
      host_options(episode::host_options(s.network)) {
  const int n = static_cast<int>(s.robots.size());
  for (int i = 0; i < n; ++i) addresses.push_back(robot_address(s.network, i));
  // A user allocator: every robot of the run finds it in the registry by its name.
  if (!s.allocator.plugin.empty()) registry.load_plugin(s.allocator.plugin);
  for (const InProcessAllocator& a : options.allocators)
    registry.add(a.name, a.description, a.make);

  WorldConfig wc;
  wc.seed = s.seed;
  wc.trajectory_period = s.outputs.sample_period_s;
  wc.tiles.layout = s.physics.tiles;
  wc.tiles.threads = s.physics.threads;
  world = could_not_run("the World could not be built", [&] {
    return std::make_unique<World>(scene_spec_of(s, models_dir), wc, &gate);
  });
  const maps::GridSpec grid = world->grid();
  occupancy = arena_occupancy(s.arena, models_dir);
  mission = std::make_unique<MissionDriver>(s, grid);

  net::MessageTap::Options tap_options;
  if (s.outputs.messages) {
    fs::create_directories(s.outputs.dir);
    tap_options.jsonl_path = (fs::path(s.outputs.dir) / "messages.jsonl").string();
  }
  tap = std::make_unique<net::MessageTap>(tap_options);
  radio = make_episode_radio(s, *world, addresses,
                             host_options.external ? std::string() : s.network.host_address);
  net::EndpointServices services{&directory, tap.get(), &world->clock(),
                                 radio ? radio->radio.get() : nullptr};

  net::FaultConfig faults;
  faults.seed = hash_tuple({s.seed, kFaultTag});
  faults.all.udp_drop = s.network.loss;
  faults.all.tcp_drop = s.network.loss;
  faults.bursts = loss_bursts(s);  // the scenario's loss events, on top of network.loss
  auto endpoint = [&](const std::string& address) {
    return endpoint_config(s, host_options, faults, address);
  };

  const bool external = host_options.external;
  if (!external) {
    host = could_not_run("the host (" + s.network.host_address + ")", [&] {
      return std::make_unique<agents::HostController>(endpoint(s.network.host_address), services,
                                                      &world->clock(), &gate);
    });
  }
  for (int i = 0; i < n; ++i) {
    agents::AgentConfig ac = agent_config(s, i, addresses, grid, host_options);
    RobotRecipe recipe{std::move(ac), s.arena, models_dir, s.seed, i};
    const std::string address = recipe.config.address;
    const std::string who = "robot " + recipe.config.name + " (" + address + ")";
    agents.push_back(could_not_run(who, [&] {
      return build_robot(std::move(recipe), endpoint(address), services, registry,
                         world->hardware(i), world->clock(), &gate);
    }));
  }

  script.rows = grid.rows;
  script.cols = grid.cols;
  for (int i = 0; i < n; ++i) {
    const RobotSpec& r = s.robots[static_cast<std::size_t>(i)];
    script.robots.push_back({addresses[static_cast<std::size_t>(i)], r.cell, facing_of(r.facing)});
  }
  script.targets = is_mission(s) ? mission->initial_targets() : s.targets;
  // Under loss the host repeats its setup and BEGIN for a while (the robots ignore copies), so
  // a lost MAP, LOC, TAR or BEGIN is made good; a lossless run sends each once, as the thesis.
  // A loss burst during the setup stretches that (event_effects.h).
  script.resend_for_s = setup_resend_for_s(s);
}

Rig::~Rig() {
  // Threads first (they use the world's bodies and the gate), then the rest.
  gate.shutdown();
  for (auto& a : agents) a->stop();
  if (host) host->stop();
}

namespace {

// What the tick callback counts of the team. settled: idle after a decision (ends the run);
// decided: has a target (moving to it, or its last decision gave one); arrived: its last
// decision ended "arrived". A failed decision settles a robot but neither decides nor arrives
// it, on the progress line. ended: robots that can do nothing more (quit, failed for good, or
// settled when `settled_ends`: a one-shot robot of the built-in host, whom no round follows).
struct TeamTally {
  int settled = 0, decided = 0, arrived = 0, quit = 0, ended = 0;
  std::vector<RobotTick> ticks;             // per robot, for the mission driver
  std::vector<agents::AgentPhase> phases;   // per robot
};

TeamTally tally_team(Rig& rig, const World& w, bool settled_ends) {
  TeamTally t;
  const int n = static_cast<int>(rig.agents.size());
  for (int i = 0; i < n; ++i) {
    auto& a = rig.agents[static_cast<std::size_t>(i)];
    const bool gone = a->finished() || rig.mission->failed_for_good(i);
    t.quit += a->finished() ? 1 : 0;
    const agents::RobotAgent::Progress p = a->progress();
    const Pose2 truth = w.true_pose(i);
    RobotTick rt;
    rt.truth = {truth.x, truth.y};
    rt.moving = p.phase == agents::AgentPhase::kMoving || p.phase == agents::AgentPhase::kStopping;
    rt.decisions = p.decisions;
    if (p.last_target_cell != kUnsetLocation) rt.last_target = p.last_target_cell;
    rt.last_motion_end_s = p.last_motion_end_s;
    t.ticks.push_back(rt);
    t.phases.push_back(p.phase);
    const bool settled_now = p.phase == agents::AgentPhase::kIdle && p.decisions > 0;
    if (rt.moving) {
      ++t.decided;
    } else if (settled_now) {
      ++t.settled;
      t.decided += p.last_target >= 0 ? 1 : 0;
      t.arrived += p.last_arrived ? 1 : 0;
    }
    t.ended += gone || (settled_now && settled_ends) ? 1 : 0;
  }
  return t;
}

// The built-in host's feeds from the mission (rounds, STOPs, TARs, by the replan policy), then
// its setup script.
void feed_host(Rig& rig, Replan replan, MissionDriver& mission) {
  rig.host->with_core([&](agents::HostCore& h, SimNanos now) {
    if (replan == Replan::kOnIdle || replan == Replan::kOnChange)
      h.set_round_feed([&mission](SimNanos) { return mission.take_round(); });
    if (replan == Replan::kOnChange)
      h.set_stop_feed([&mission](SimNanos) { return mission.take_stop(); });
    if (replan == Replan::kAutonomous)
      h.set_tar_feed([&mission](SimNanos) { return mission.take_tar(); });
    h.run_script(rig.script, now);
  });
}

}  // namespace

RigRun run_rig(Rig& rig, const Scenario& s, const EpisodeOptions& options) {
  World& world = *rig.world;
  const int n = static_cast<int>(rig.agents.size());
  const bool external = rig.host_options.external;
  const auto wall_start = std::chrono::steady_clock::now();
  if (rig.host) rig.host->start();
  for (auto& a : rig.agents) a->start();
  const Replan replan = s.mission.replan;
  MissionDriver& mission = *rig.mission;
  const StallWindows stalls(s);  // the scenario's stall events: jammed wheels
  if (rig.host) feed_host(rig, replan, mission);

  // Done = every robot idle after a decision (external host: every robot quit; a mission: every
  // target served or cancelled), or every robot finished and nothing else can happen: each
  // quit (QUIT), failed with no recover event to come, or (one decision, no mission) idle after
  // its decision. Checked in the tick callback, which runs after the gate saw every agent parked
  // (lockstep), so the check does not race the agents.
  bool done = false;
  bool all_finished = false;
  auto last_report = wall_start;
  world.set_tick_callback([&](const World& w) {
    if (rig.radio) rig.radio->nodes->update(w);  // positions for what the agents send next
    const TeamTally t = tally_team(rig, w, replan == Replan::kNone && !external);
    for (const EventSpec& e : mission.on_tick(w.clock().now_s(), t.ticks, t.phases)) {
      // Every agent is parked here (lockstep): the switch takes effect at the next tick.
      rig.agents[static_cast<std::size_t>(e.robot)]->set_powered(e.kind == EventKind::kRecover);
    }
    // Stalls: the wheels jam from the first tick at or after at_s to the first at or after
    // at_s + for_s (the body then reports its behaviours' STALL itself).
    for (int i = 0; i < n && !stalls.empty(); ++i) {
      world.body(i).set_wheels_blocked(stalls.blocked(i, w.clock().now()));
    }
    if (external) {
      done = t.quit == n;
    } else if (replan == Replan::kNone) {
      done = t.settled == n && !mission.service_pending();
    } else {
      done = mission.finished();
    }
    // Nothing else can happen: end now, with the reason, instead of at the time limit.
    all_finished = !done && t.ended == n && !mission.service_pending();
    done = done || all_finished;
    if (options.on_progress) {
      const auto now = std::chrono::steady_clock::now();
      if (done || now - last_report >= options.progress_every) {
        last_report = now;
        options.on_progress({w.clock().now_s(),
                             std::chrono::duration<double>(now - wall_start).count(), n,
                             t.decided, t.arrived});
      }
    }
  });
  RigRun run;
  run.completed = world.run_until([&] { return done; }, s.time_limit_s);
  run.all_finished = run.completed && all_finished;
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  world.set_tick_callback(nullptr);

  // Stop the threads before anyone reads their results.
  rig.gate.shutdown();
  for (auto& a : rig.agents) a->stop();
  if (rig.host) rig.host->stop();
  rig.tap->flush();
  return run;
}

}  // namespace garcia::episode
