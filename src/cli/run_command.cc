// `arena run [SCENARIO.json]`: one episode; without a file, the built-in default (the thesis's
// Figure 24 setup). Options override scenario fields. Writes result.json, trajectories.csv,
// messages.jsonl and paths.png into --out. Exit 0 when the episode completed; 3 time limit,
// 4 no agreement; 1 for a bad scenario or option (the message names the field). --host external
// leaves the host to a program outside the process; --bind/--broadcast put the robots on any
// interface; --allow-hosts limits who may command them.
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "episode/catalog.h"
#include "episode/default_scenario.h"
#include "episode/episode.h"
#include "episode/progress_line.h"
#include "episode/result_json.h"
#include "episode/scenario_json.h"
#include "net/address.h"
#include "net/address_range.h"
#include "net/allow_list.h"
#include "physics/scene_builder.h"

namespace garcia::cli {

namespace {

struct RunArgs {
  std::string scenario;                  // file; empty = built-in default
  std::optional<std::string> allocator;  // overrides
  std::optional<std::string> planner;
  std::optional<std::uint64_t> seed;
  std::optional<int> robots;
  std::optional<int> targets;
  std::optional<std::string> clock;
  std::optional<double> rtf;
  std::optional<std::string> out;
  std::optional<double> time_limit;
  std::optional<double> loss;
  std::optional<int> udp_port;
  std::optional<int> tcp_port;
  std::string host = "built-in";            // built-in or external
  std::optional<int> expected_robots;       // external: team size to wait for
  std::optional<std::string> bind;          // robot addresses A-B instead of loopback
  std::optional<std::string> broadcast;     // broadcast address for --bind
  std::optional<std::string> host_address;  // built-in host's address
  std::optional<std::string> allow_hosts;   // CONTROL only from CIDR[,CIDR]
  bool no_image = false;
  bool quiet = false;
};

// --host, --expected-robots and --allow-hosts as the episode takes them.
episode::HostOptions host_options(const RunArgs& a) {
  episode::HostOptions h;
  h.external = a.host == "external";
  if (a.expected_robots) {
    if (!h.external) {
      throw std::invalid_argument(
          "--expected-robots is for --host external (the built-in host "
          "knows the team); leave it out or add --host external");
    }
    h.expected_robots = *a.expected_robots;
  }
  if (a.allow_hosts) h.allow_control = net::AllowList::parse(*a.allow_hosts);
  return h;
}

// --bind / --broadcast / --host-address: robot i gets the range's i-th address (they must
// share the first three octets, as the scenario's robot_base + i layout does).
void apply_addresses(const RunArgs& a, bool external, episode::Scenario* s) {
  if (a.broadcast) s->network.broadcast = *a.broadcast;
  if (a.host_address) s->network.host_address = *a.host_address;
  const std::size_t n = s->robots.size();
  std::vector<std::string> bound;
  if (a.bind) {
    bound = net::parse_address_range(*a.bind).take(n);
    if ((*net::parse_ipv4(bound.front()) >> 8) != (*net::parse_ipv4(bound.back()) >> 8)) {
      throw std::invalid_argument("--bind '" + *a.bind + "': the " + std::to_string(n) +
                                  " robot addresses " + bound.front() + ".." + bound.back() +
                                  " cross a /24 boundary; pick a range inside one /24");
    }
    s->network.robot_base = bound.front();
  } else if (a.broadcast || a.host_address) {
    for (std::size_t i = 0; i < n; ++i) {
      bound.push_back(episode::robot_address(s->network, static_cast<int>(i)));
    }
  }
  if (bound.empty()) return;
  if (!external) bound.push_back(s->network.host_address);
  try {
    net::check_broadcast(s->network.broadcast, bound);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--broadcast: ") + e.what() +
                                (external ? "" : " (the built-in host binds --host-address)"));
  }
}

// The scenario as the user asked for it: file or default, then the overrides.
episode::Scenario build_scenario(const RunArgs& a, const episode::Catalog& catalog) {
  episode::Scenario s =
      a.scenario.empty() ? episode::default_scenario() : episode::load_scenario_file(a.scenario);
  if (a.allocator) s.allocator = {*a.allocator, nlohmann::json::object()};
  if (a.planner) s.planner = *a.planner;
  if (a.seed) s.seed = *a.seed;
  if (a.rtf) {
    s.clock.rtf = *a.rtf;
    s.clock.mode = episode::ClockKind::kRealtime;  // --rtf means paced, unless --clock says
  }
  if (a.clock) {
    s.clock.mode =
        *a.clock == "realtime" ? episode::ClockKind::kRealtime : episode::ClockKind::kLockstep;
  }
  if (a.out) s.outputs.dir = *a.out;
  if (a.time_limit) s.time_limit_s = *a.time_limit;
  if (a.loss) s.network.loss = *a.loss;
  if (a.udp_port) s.network.udp_port = *a.udp_port;
  if (a.tcp_port) s.network.tcp_port = *a.tcp_port;
  if (a.no_image) s.outputs.image = false;
  if (a.host == "external") {
    if (a.clock && *a.clock == "lockstep") {
      throw std::invalid_argument(
          "--host external needs --clock realtime: the lockstep clock cannot wait for a host "
          "outside this process (leave --clock out; --rtf sets the pace, default 1)");
    }
    s.clock.mode = episode::ClockKind::kRealtime;
  }
  if (a.robots || a.targets) {
    // Random free cells need the arena's grid; an unknown arena is reported by check_against.
    const episode::ArenaInfo* arena = catalog.find_arena(s.arena);
    if (arena == nullptr) episode::check_against(s, catalog);
    if (a.robots) episode::place_random_robots(&s, arena->grid, *a.robots);
    if (a.targets) episode::place_random_targets(&s, arena->grid, *a.targets);
  }
  apply_addresses(a, a.host == "external", &s);
  episode::check_scenario(s);
  episode::check_against(s, catalog);
  return s;
}

void run(const RunArgs& a) {
  const std::string models = default_models_dir();
  const episode::Scenario s = build_scenario(a, episode::builtin_catalog(models));
  episode::ProgressLine progress(!a.quiet);
  episode::EpisodeOptions options;
  options.models_dir = models;
  options.host = host_options(a);
  if (!options.host.external && !options.host.allow_control.allows(s.network.host_address)) {
    throw std::invalid_argument("--allow-hosts " + options.host.allow_control.to_string() +
                                " leaves out the built-in host (" + s.network.host_address +
                                "), so nothing could command the robots; add it or use "
                                "--host external");
  }
  if (progress.active()) {
    options.on_progress = [&progress](const episode::EpisodeProgress& p) {
      char line[160];
      std::snprintf(line, sizeof line,
                    "sim %7.1f s | %6.1fx real time | decided %d/%d | arrived %d/%d", p.sim_s,
                    p.wall_s > 0 ? p.sim_s / p.wall_s : 0.0, p.decided, p.robots, p.arrived,
                    p.robots);
      progress.update(line);
    };
  }
  const episode::EpisodeRun result = episode::run_episode(s, options);
  progress.finish();
  episode::write_episode_outputs(result);
  const std::string summary = episode::one_line_summary(result.result);
  std::printf("%s\n", summary.c_str());
  std::printf("outputs in %s/\n", s.outputs.dir.c_str());
  const int code = episode::exit_code(result.result.outcome);
  if (code != 0)
    throw CommandError(code, "episode " + std::string(to_string(result.result.outcome)) + ": " +
                                 result.result.reason);
}

}  // namespace

CLI::App* add_run_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run one episode: the host sets up MAP/LOC/TAR and BEGIN over loopback UDP/TCP, the "
      "robots decide and drive in MuJoCo. Without SCENARIO, the built-in default: the thesis's "
      "10x8 map, 3 robots, 4 targets (Figure 24), column-decided, thesis-grid, lockstep. Writes "
      "result.json, trajectories.csv, messages.jsonl and paths.png. Exit status: 0 completed, "
      "3 time limit, 4 no agreement, 1 bad scenario or option");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("scenario", a->scenario, "Scenario JSON file (schemas/scenario.schema.json)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--allocator", a->allocator,
                  "Allocator name (see `arena list allocators`); default: the scenario's, "
                  "column-decided");
  cmd->add_option("--planner", a->planner,
                  "thesis-grid or direct; default: the scenario's, thesis-grid");
  cmd->add_option("--seed", a->seed, "Seed of every random draw; default: the scenario's, 1");
  cmd->add_option("--robots", a->robots,
                  "Place this many robots at random free cells (from the seed)")
      ->check(CLI::Range(1, 200));
  cmd->add_option("--targets", a->targets,
                  "Place this many targets at random free cells (from the seed)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--clock", a->clock,
                  "lockstep (as fast as the CPU, reproducible) or realtime; default: the "
                  "scenario's, lockstep")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  cmd->add_option("--rtf", a->rtf,
                  "Real-time factor for the realtime clock (implies --clock realtime); default 1");
  cmd->add_option("--out", a->out, "Output directory; default: the scenario's, out");
  cmd->add_option("--time-limit", a->time_limit,
                  "Simulated seconds before the episode is cut off; default: the scenario's, 300");
  cmd->add_option(
      "--loss", a->loss,
      "Probability that a datagram or TCP message is dropped; default: the scenario's, 0");
  cmd->add_option("--udp-port", a->udp_port, "UDP port; default: the scenario's, 8025");
  cmd->add_option("--tcp-port", a->tcp_port, "TCP port; default: the scenario's, 8100");
  cmd->add_option("--host", a->host,
                  "built-in: the run's own host sends MAP/LOC/TAR/BEGIN; external: no host, the "
                  "robots beacon and wait for a program outside (PROTOCOL.md); ends on QUIT or "
                  "the time limit; realtime clock")
      ->check(CLI::IsMember({"built-in", "external"}))
      ->capture_default_str();
  cmd->add_option("--expected-robots", a->expected_robots,
                  "--host external: team size each robot waits for before deciding (0: whoever "
                  "is known at BEGIN); default 0")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--bind", a->bind,
                  "Robot addresses A-B (or A) on any interface instead of the loopback layout; "
                  "robot i gets the i-th");
  cmd->add_option("--broadcast", a->broadcast,
                  "Broadcast address reaching every robot (e.g. 10.77.0.255); default: the "
                  "scenario's, 127.255.255.255");
  cmd->add_option("--host-address", a->host_address,
                  "Address of the built-in host; default: the scenario's, 127.0.0.2");
  cmd->add_option("--allow-hosts", a->allow_hosts,
                  "CONTROL (STOP, QUIT, ...) only from CIDR[,CIDR]; others are logged and "
                  "ignored; default: everyone");
  cmd->add_flag("--no-image", a->no_image, "Do not render paths.png");
  cmd->add_flag("--quiet,-q", a->quiet, "No progress line");
  cmd->callback([a] { run(*a); });
  return cmd;
}

}  // namespace garcia::cli
