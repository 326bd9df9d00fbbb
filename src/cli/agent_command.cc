// `arena agent`: one robot as a standalone process, as on a robot's own computer. It speaks
// docs/protocol.md on its own address, broadcast address and ports, decides with the allocator and
// planner given, and moves either a one-robot simulated Garcia of its own (--body sim: a MuJoCo
// World in realtime) or no body at all (--body none: behaviours complete at once). It joins
// simulated robots and real hosts as an equal, and ends on QUIT, a signal or --time-limit,
// then writes --result FILE (JSON) if asked.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/agent_config.h"
#include "episode/robot_assembly.h"
#include "agents/agent_rng.h"
#include "alloc/registry.h"
#include "agents/robot_agent.h"
#include "cli/agent_report.h"
#include "cli/commands.h"
#include "cli/instant_body.h"
#include "cli/scenario_options.h"
#include "core/lockstep_gate.h"
#include "core/log.h"
#include "core/rng.h"
#include "episode/arena_occupancy.h"
#include "episode/planner_choice.h"
#include "net/address.h"
#include "net/address_range.h"
#include "net/allow_list.h"
#include "physics/scene_builder.h"
#include "physics/world.h"

namespace garcia::cli {
namespace {

volatile std::sig_atomic_t g_signal = 0;  // set by SIGINT / SIGTERM
extern "C" void on_signal(int s) {
  g_signal = s;
}

struct AgentOptions {
  std::string address;                              // own IPv4
  std::string broadcast = net::kLoopbackBroadcast;  // where broadcasts go
  int udp_port = net::kDefaultUdpPort;              // UDP port
  int tcp_port = net::kDefaultTcpPort;              // TCP port
  std::string name = "r0";                          // body name
  std::string body = "sim";                         // sim or none
  std::string arena = "thesis-10x8";         // arena (grid geometry; the world for --body sim)
  std::string models_dir;                    // empty = default
  std::vector<int> start = {0, 0};           // start cell ROW COL (the host's LOC moves it)
  std::string allocator = "column-decided";  // registry name
  std::vector<std::string> params;           // key=value for the allocator
  std::vector<std::string> plugins;          // allocator plugins to load
  std::string planner = "auto";              // planner, or auto (episode/planner_choice.h)
  std::string costs = "euclidean";           // PREF values: euclidean or path
  double beacon_min_s = 5.0;                 // beacon interval bounds (listing: 5..20 s)
  double beacon_max_s = 20.0;
  double query_interval_s = 1.0;   // WHERE / WHAT repeat
  double answer_timeout_s = 30.0;  // silent robots are left out after this
  int expected_robots = 0;         // team size to wait for (0: whoever is known)
  bool tiebreak = true;            // the thesis's random tie-break on distances
  std::string allow_hosts;         // CIDR list; empty = everyone
  std::string control_key;         // team key file (docs/security.md); empty = none
  std::string control_auth;        // off, sign, require; empty = require with a key
  std::uint64_t seed = 1;          // the run's seed
  int index = 0;                   // robot index in the run (its random stream)
  double rtf = 1.0;                // sim seconds per wall second
  double time_limit_s = 0;         // 0 = until QUIT or a signal
  std::string result;              // JSON result file; empty = none
  std::string ready_file;          // written once the sockets are bound; empty = none
};

// Writes `path` whole or not at all (a temporary file renamed into place), so a reader that
// sees the file sees its content: the robot's address, once its sockets are bound.
void write_ready_file(const std::string& path, const std::string& address) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    if (!f) throw std::runtime_error("--ready-file " + path + ": cannot write " + tmp);
    f << address << "\n";
  }
  std::filesystem::rename(tmp, path);
}

alloc::Params parse_params(const std::vector<std::string>& items) {
  alloc::Params p;
  for (const std::string& s : items) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("--param '" + s + "': write key=value");
    }
    p[s.substr(0, eq)] = s.substr(eq + 1);
  }
  return p;
}

// Check what CLI11 cannot; returns the endpoint config.
net::EndpointConfig endpoint_config(const AgentOptions& o) {
  const auto a = net::parse_ipv4(o.address);
  if (!a || !net::is_bindable_unicast(*a)) {
    throw std::invalid_argument(
        "--address '" + o.address +
        "' is not a unicast IPv4 address of this machine (e.g. 10.77.0.20)");
  }
  net::check_broadcast(o.broadcast, {o.address});
  net::EndpointConfig e;
  e.address = o.address;
  e.broadcast_address = o.broadcast;
  e.udp_port = static_cast<std::uint16_t>(o.udp_port);
  e.tcp_port = static_cast<std::uint16_t>(o.tcp_port);
  if (!o.allow_hosts.empty()) e.allow_control = net::AllowList::parse(o.allow_hosts);
  e.auth = net::auth_config(o.control_auth, o.control_key);
  return e;
}

// Sim seconds `run` may last: the time limit, or (0) until QUIT or a signal.
double run_span_s(const AgentOptions& o) {
  return o.time_limit_s > 0 ? o.time_limit_s : 1e12;
}

// How the run ended, once the clock stopped.
std::string ended_by(const agents::RobotAgent& agent) {
  if (agent.finished()) return "quit";
  if (g_signal != 0) return "signal";
  return "time-limit";
}

// --body none: no World, so this drives the clock itself, one control tick at a time through
// the gate (realtime: the gate sleeps until the wall clock reaches each tick).
void run_bare_clock(SimClock& clock, LockstepGate& gate, const agents::RobotAgent& agent,
                    double span_s) {
  const SimNanos end = clock.now() + from_seconds(span_s);
  while (!agent.finished() && g_signal == 0 && clock.now() < end) {
    gate.await_quiescence();
    const SimNanos next = clock.now() + from_seconds(WorldConfig{}.control_period);
    clock.advance_to(next);
    gate.release_tick(next);
  }
}

void run(const AgentOptions& o) {
  net::EndpointConfig ep = endpoint_config(o);
  if (o.start.size() != 2) throw std::invalid_argument("--start takes ROW COL");
  alloc::AllocatorRegistry registry;
  for (const std::string& p : o.plugins) registry.load_plugin(p);

  agents::AgentConfig cfg;
  cfg.address = o.address;
  cfg.name = o.name;
  cfg.allocator = o.allocator;
  cfg.allocator_params = parse_params(o.params);
  cfg.costs = o.costs;
  cfg.beacon_min_s = o.beacon_min_s;
  cfg.beacon_max_s = o.beacon_max_s;
  cfg.query_interval_s = o.query_interval_s;
  cfg.answer_timeout_s = o.answer_timeout_s;
  cfg.expected_robots = o.expected_robots;
  cfg.tiebreak = o.tiebreak;
  const std::string models = o.models_dir.empty() ? default_models_dir() : o.models_dir;
  // The gate's realtime mode paces the clock (the World's ticks, or the bare clock's).
  LockstepGate::Options go;
  go.mode = ClockMode::kRealtime;
  go.rtf = o.rtf;
  LockstepGate gate(go);

  std::unique_ptr<World> world;
  std::unique_ptr<SimClock> bare_clock;
  std::unique_ptr<InstantBody> instant;
  RobotHardware* body = nullptr;
  const SimClock* clock = nullptr;
  if (o.body == "sim") {
    SceneSpec spec;
    spec.arena = o.arena;
    spec.models_dir = models;
    spec.robots.push_back(RobotPlacement{o.name, Cell{o.start[0], o.start[1]}, maps::kYawNorth, {}});
    WorldConfig wc;
    wc.seed = o.seed;
    wc.trajectory_period = 0;
    world = std::make_unique<World>(build_scene(spec), wc, &gate);
    cfg.grid = world->grid();
    body = &world->hardware(0);
    clock = &world->clock();
  } else {
    cfg.grid = arena_grid(o.arena, models);
    if (!cfg.grid.contains(o.start[0], o.start[1])) {
      throw std::invalid_argument("--start " + std::to_string(o.start[0]) + " " +
                                  std::to_string(o.start[1]) + " is outside the map of arena '" +
                                  o.arena + "' (" + cfg.grid.describe() + ": rows 0.." +
                                  std::to_string(cfg.grid.rows - 1) + ", cols 0.." +
                                  std::to_string(cfg.grid.cols - 1) + ")");
    }
    bare_clock = std::make_unique<SimClock>();
    instant = std::make_unique<InstantBody>(o.name, *bare_clock);
    const maps::Point2 c = cfg.grid.cell_center(o.start[0], o.start[1]);
    instant->place(Pose2{c.x, c.y, maps::kYawNorth});
    body = instant.get();
    clock = bare_clock.get();
  }

  // Built as an episode builds its robot `index`: the arena's onboard map, auto picks by it,
  // the same random stream.
  cfg.planner = o.planner;
  const std::unique_ptr<agents::RobotAgent> robot = episode::build_robot(
      episode::RobotRecipe{cfg, o.arena, models, o.seed, o.index}, ep, {}, registry, *body,
      *clock, &gate);
  agents::RobotAgent& agent = *robot;
  GARCIA_LOG(kInfo, "agent") << o.address << ": standalone robot '" << o.name << "' body " << o.body
                             << ", UDP " << o.broadcast << ":" << o.udp_port << ", TCP "
                             << o.address << ":" << o.tcp_port << ", CONTROL from "
                             << ep.allow_control.to_string();
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  agent.start();
  if (!o.ready_file.empty()) write_ready_file(o.ready_file, o.address);
  if (world) {
    world->run_until([&] { return agent.finished() || g_signal != 0; }, run_span_s(o));
  } else {
    run_bare_clock(*bare_clock, gate, agent, run_span_s(o));
  }
  const std::string ended = ended_by(agent);
  gate.shutdown();
  agent.stop();
  GARCIA_LOG(kInfo, "agent") << o.address << ": ended (" << ended << ") at " << clock->now_s()
                             << " s";
  if (!o.result.empty()) {
    nlohmann::json j = agent_result_json(agent.result());
    j["ended"] = ended;
    j["body"] = o.body;
    j["sim_s"] = clock->now_s();
    j["endpoint"] = endpoint_stats_json(agent.endpoint_stats());
    j["allow_hosts"] = ep.allow_control.to_string();
    j["control_auth"] = net::auth_mode_name(ep.auth.mode);
    if (world) {
      const Pose2 p = world->true_pose(0);
      j["true_pose"] = {p.x, p.y, p.yaw};
      j["true_cell"] = {cfg.grid.cell_of(p.x, p.y).row, cfg.grid.cell_of(p.x, p.y).col};
    }
    write_json_file(o.result, j);
  }
}

}  // namespace

CLI::App* add_agent_command(CLI::App& app) {
  auto o = std::make_shared<AgentOptions>();
  CLI::App* cmd = app.add_subcommand(
      "agent", "One robot as a standalone process (own address, ports, allocator, planner, body)");
  cmd->add_option("--address", o->address, "own IPv4 address (field 1; TCP server)")->required();
  cmd->add_option("--broadcast", o->broadcast, "broadcast address of its subnet")
      ->capture_default_str();
  cmd->add_option("--udp-port", o->udp_port, "UDP port")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  cmd->add_option("--tcp-port", o->tcp_port, "TCP port")
      ->check(CLI::Range(1, 65535))
      ->capture_default_str();
  cmd->add_option("--name", o->name, "body name")->capture_default_str();
  cmd->add_option("--body", o->body,
                  "sim: a one-robot simulated Garcia; none: moves complete at once")
      ->check(CLI::IsMember({"sim", "none"}))
      ->capture_default_str();
  cmd->add_option("--arena", o->arena,
                  registry_help("arena: one of {arenas}, or a file (grid geometry; the world "
                                "for sim)"))
      ->capture_default_str();
  cmd->add_option("--models-dir", o->models_dir, "models directory (default: built-in)");
  cmd->add_option("--start", o->start, "start cell ROW COL before the host's LOC")->expected(2);
  cmd->add_option("--allocator", o->allocator, registry_help("allocator: one of {allocators}"))
      ->capture_default_str();
  cmd->add_option("--param", o->params, "allocator parameter key=value (repeat)");
  cmd->add_option("--plugin", o->plugins, "allocator plugin shared library to load (repeat)");
  cmd->add_option("--planner", o->planner,
                  registry_help("planner: one of {planners}, or auto: astar on an arena whose "
                                "occupancy map blocks a cell, else thesis-grid (a standalone "
                                "robot does not know its team's size: give a team of 10 or "
                                "more prioritized)"))
      ->capture_default_str();
  cmd->add_option("--costs", o->costs,
                  "PREF values: euclidean (cell distance, the thesis) or path (the planner's "
                  "path cost in metres); every robot of a team must use the same")
      ->check(CLI::IsMember({"euclidean", "path"}))
      ->capture_default_str();
  cmd->add_option("--beacon-min", o->beacon_min_s, "shortest s between beacons")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--beacon-max", o->beacon_max_s, "longest s between beacons")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--query-interval", o->query_interval_s, "s between WHERE/WHAT repeats")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--answer-timeout", o->answer_timeout_s, "s before a silent robot is left out")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--expected-robots", o->expected_robots, "team size to wait for (0: any)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("!--no-tiebreak", o->tiebreak, "no random tie-break on distances");
  cmd->add_option("--allow-hosts", o->allow_hosts, "CONTROL only from CIDR[,CIDR] (default all)");
  cmd->add_option("--control-key", o->control_key,
                  "Team key file: sign and verify CONTROL and robot claims (docs/security.md)");
  cmd->add_option("--control-auth", o->control_auth,
                  "off, sign or require (default: require with a key, off without)");
  cmd->add_option("--seed", o->seed, "seed of the robot's random streams")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--index", o->index,
                  "robot index in the run: with --seed, the same random streams (beacons, "
                  "tie-breaks) as robot INDEX of `arena run` with that seed")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--rtf", o->rtf, "sim seconds per wall second")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit_s, "sim s before ending without QUIT (0: none)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--result", o->result, "write the robot's JSON result here");
  cmd->add_option("--ready-file", o->ready_file,
                  "write the robot's address to this file once its UDP and TCP sockets are "
                  "bound (for scripts that start robots and must know when they listen)");
  cmd->callback([o] { run(*o); });
  return cmd;
}

}  // namespace garcia::cli
