// `arena run [SCENARIO.json]`: one episode; without a file, the built-in default (the thesis's
// Figure 24 setup). Options override scenario fields. Writes result.json, trajectories.csv,
// messages.jsonl and paths.png into --out. Exit 0 when the episode completed (every robot
// decided and every robot with a target reached it); 3 time limit, 4 no agreement, 5 could not
// run, 6 no decision, 7 not reached; 1 for a bad scenario or option (the message names the field).
// --host external leaves the host to a program outside the process; --bind/--broadcast put the
// robots on any interface; --allow-hosts limits who may command them. This file only parses: the
// options become episode::ScenarioOverrides, applied and checked by the episode (overrides.h).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "cli/commands.h"
#include "core/log.h"
#include "episode/catalog.h"
#include "episode/default_scenario.h"
#include "episode/episode.h"
#include "episode/overrides.h"
#include "episode/progress_line.h"
#include "episode/result_json.h"
#include "episode/scenario_json.h"
#include "physics/scene_builder.h"

namespace garcia::cli {

namespace {

// What the command line said: the scenario file and its overrides (applied by the episode).
struct RunArgs {
  std::string scenario;                  // file; empty = built-in default
  episode::ScenarioOverrides overrides;  // every option that changes the scenario
  std::optional<std::string> clock;      // lockstep or realtime (into overrides.clock)
  std::string host = "built-in";         // built-in or external (into overrides.host)
  bool quiet = false;                    // no progress line
};

void run(RunArgs a) {
  if (a.clock) {
    a.overrides.clock = *a.clock == "realtime" ? ClockMode::kRealtime : ClockMode::kLockstep;
  }
  if (a.host == "external") a.overrides.host = episode::HostKind::kExternal;
  const std::string models = default_models_dir();
  episode::Scenario base =
      a.scenario.empty() ? episode::default_scenario() : episode::load_scenario_file(a.scenario);
  // No file, and --arena, --robots and --targets replace the default's whole layout: the run is
  // named after its arena (not the default's "thesis-figure-24").
  const episode::ScenarioOverrides& o = a.overrides;
  if (a.scenario.empty() && o.arena && o.robots && o.targets) base.name = *o.arena;
  const episode::Scenario s =
      episode::apply_overrides(std::move(base), a.overrides, episode::builtin_catalog(models));
  // --quiet: no progress line and no info lines; warnings and errors still show.
  if (a.quiet && garcia::log_level() < garcia::LogLevel::kWarn) {
    garcia::set_log_level(garcia::LogLevel::kWarn);
  }
  episode::ProgressLine progress(!a.quiet);
  episode::EpisodeOptions options;
  options.models_dir = models;
  if (progress.active()) {
    options.on_progress = [&progress, limit = s.time_limit_s](const episode::EpisodeProgress& p) {
      char line[160];
      std::snprintf(line, sizeof line,
                    "sim %7.1f of %.0f s | %6.1fx real time | decided %d/%d | arrived %d/%d",
                    p.sim_s, limit, p.wall_s > 0 ? p.sim_s / p.wall_s : 0.0, p.decided, p.robots,
                    p.arrived, p.robots);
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
      "result.json, trajectories.csv, messages.jsonl and paths.png. Exit status: 0 completed "
      "(every robot decided and every robot with a target ended within reach_radius_m, default "
      "0.10 m, of its target cell's centre), 3 time limit, 4 no agreement, 5 could not run, 6 "
      "no decision (a robot's decision failed: an allocator, plugin or planner threw, or it "
      "never decided), 7 not reached (every robot stopped, but one with a target is not there: "
      "the reason names it and why, e.g. a STALL against an obstacle), 1 bad scenario or option "
      "(also a robot or target in a cell an obstacle covers)");
  auto a = std::make_shared<RunArgs>();
  // No ExistingFile check here: it would run before CLI11 reports an unknown option, so
  // `run --no-such-option 3` said "File does not exist: 3". Loading names a missing file.
  cmd->add_option("scenario", a->scenario, "Scenario JSON file (schemas/scenario.schema.json)");
  cmd->add_option("--allocator", a->overrides.allocator,
                  "Allocator name (see `arena list allocators`); default: the scenario's, "
                  "column-decided");
  cmd->add_option(
      "--arena", a->overrides.arena,
      "Arena (see `arena list arenas`), or open-RxC for a generated open field of R x C "
      "cells; with --robots and --targets no scenario file is needed; default: the "
      "scenario's, thesis-10x8");
  cmd->add_option("--allocator-plugin", a->overrides.allocator_plugin,
                  "Shared library exporting a user allocator (docs/allocators.md); every robot "
                  "of the run uses it, under its own name unless --allocator names it")
      ->check(CLI::ExistingFile);
  cmd->add_option("--planner", a->overrides.planner,
                  "Planner: thesis-grid, direct, astar, prioritized or thesis-grid-no-final-pivot "
                  "(thesis-grid without its pivots to North; `arena list planners`), or "
                  "auto: astar on an arena whose "
                  "occupancy map blocks a cell, else thesis-grid; default: the scenario's, auto");
  cmd->add_option("--replan", a->overrides.replan,
                  "Mission replan policy (mission.replan, docs/missions.md): none (one decision, "
                  "the thesis), on-idle (the host sends the open targets and BEGIN again when the "
                  "team is idle), autonomous (after the first round the robots start every round "
                  "themselves; the host only sends TAR when targets appear), on-change (as "
                  "on-idle, and a new or cancelled target or a failed or recovered robot makes "
                  "the host STOP the team and decide again); default: the scenario's, none")
      ->check(CLI::IsMember({"none", "on-idle", "autonomous", "on-change"}));
  cmd->add_option(
      "--tiles", a->overrides.tiles,
      "How the physics steps (physics.tiles): 1, one MuJoCo model; auto, tiles of "
      "about 80 robots when the team is larger than 200; or COLSxROWS. Tiles are separate "
      "models that hand robots over at their borders (docs/architecture.md, "
      "\"Tiles\"); default: the scenario's, 1");
  cmd->add_option("--physics-threads", a->overrides.physics_threads,
                  "Threads stepping the tiles (physics.threads; results do not depend on it); "
                  "default: the scenario's, 1")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--costs", a->overrides.costs,
                  "What robots rank targets by (allocator.costs): euclidean, the straight-line "
                  "cell distance (the thesis), or path, the planner's path cost in metres of "
                  "wheel travel; default: the scenario's, euclidean")
      ->check(CLI::IsMember({"euclidean", "path"}));
  cmd->add_option("--seed", a->overrides.seed,
                  "Seed of every random draw; default: the scenario's, 1")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--robots", a->overrides.robots,
                  "Place this many robots at random free cells (from the seed)")
      ->check(CLI::Range(1, 200));
  cmd->add_option("--targets", a->overrides.targets,
                  "Place this many targets at random free cells (from the seed)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--clock", a->clock,
                  "lockstep (as fast as the CPU, reproducible) or realtime; default: the "
                  "scenario's, lockstep")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  cmd->add_option("--rtf", a->overrides.rtf,
                  "Real-time factor for the realtime clock (implies --clock realtime); default 1");
  cmd->add_option("--out", a->overrides.out, "Output directory; default: the scenario's, out");
  cmd->add_option("--time-limit", a->overrides.time_limit,
                  "Simulated seconds before the episode is cut off; default: the scenario's, 300");
  cmd->add_option(
      "--loss", a->overrides.loss,
      "Probability that a datagram or TCP message is dropped; default: the scenario's, 0");
  cmd->add_option("--udp-port", a->overrides.udp_port, "UDP port; default: the scenario's, 8025");
  cmd->add_option("--tcp-port", a->overrides.tcp_port, "TCP port; default: the scenario's, 8100");
  cmd->add_option(
         "--host", a->host,
         "built-in: the run's own host sends MAP/LOC/TAR/BEGIN; external: no host, the "
         "robots beacon and wait for a program outside (docs/protocol.md); ends on QUIT or "
         "the time limit; realtime clock")
      ->check(CLI::IsMember({"built-in", "external"}))
      ->capture_default_str();
  cmd->add_option("--expected-robots", a->overrides.expected_robots,
                  "--host external: team size each robot waits for before deciding (0: whoever "
                  "is known at BEGIN); default 0")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--bind", a->overrides.bind,
                  "Robot addresses A-B (or A) on any interface instead of the loopback layout; "
                  "robot i gets the i-th");
  cmd->add_option("--broadcast", a->overrides.broadcast,
                  "Broadcast address reaching every robot (e.g. 10.77.0.255); default: the "
                  "scenario's, 127.255.255.255");
  cmd->add_option("--host-address", a->overrides.host_address,
                  "Address of the built-in host; default: the scenario's, 127.0.0.2");
  cmd->add_option("--allow-hosts", a->overrides.allow_hosts,
                  "CONTROL (STOP, QUIT, ...) only from CIDR[,CIDR]; others are logged and "
                  "ignored; default: everyone");
  cmd->add_option("--radio", a->overrides.radio,
                  "Radio between the simulated endpoints (radio.model, docs/radio.md): perfect, "
                  "disc (delivered within --radio-range, never beyond), log-distance (path loss, "
                  "shadowing, packet error), or a preset: wifi (gz-sim RFComms' defaults), "
                  "range-and-bearing (ARGoS foot-bot's: 3 m, walls); default: the scenario's, "
                  "perfect");
  cmd->add_option("--radio-range", a->overrides.radio_range,
                  "Radio range in metres (radio.range_m: the disc's radius, log-distance's "
                  "maximum range)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--radio-walls", a->overrides.radio_walls,
                "A link whose straight line crosses a wall or obstacle is blocked (radio.walls)");
  cmd->add_option("--radio-capacity", a->overrides.radio_capacity,
                  "Each node's transmit capacity in bits per 1 s window; beyond it messages are "
                  "lost (radio.capacity_bps; default: unlimited)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--radio-drop", a->overrides.radio_drop,
                  "Probability an in-range message is lost anyway (radio.drop_prob, ARGoS's "
                  "packet_drop_prob)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--no-image", a->overrides.no_image, "Do not render paths.png");
  cmd->add_flag("--quiet,-q", a->quiet, "No progress line and no info log lines");
  cmd->callback([a] { run(*a); });
  return cmd;
}

}  // namespace garcia::cli
