// `arena run [SCENARIO.json]`: one episode; without a file, the built-in default (the thesis's
// Figure 24 setup). Options override scenario fields. Writes result.json, trajectories.csv,
// messages.jsonl and paths.png into --out. Exit 0 when the episode completed; 3 time limit,
// 4 no agreement; 1 for a bad scenario or option (the message names the field).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "episode/catalog.h"
#include "episode/default_scenario.h"
#include "episode/episode.h"
#include "episode/progress_line.h"
#include "episode/result_json.h"
#include "episode/scenario_json.h"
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
  bool no_image = false;
  bool quiet = false;
};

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
  if (a.robots || a.targets) {
    // Random free cells need the arena's grid; an unknown arena is reported by check_against.
    const episode::ArenaInfo* arena = catalog.find_arena(s.arena);
    if (arena == nullptr) episode::check_against(s, catalog);
    if (a.robots) episode::place_random_robots(&s, arena->grid, *a.robots);
    if (a.targets) episode::place_random_targets(&s, arena->grid, *a.targets);
  }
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
  cmd->add_flag("--no-image", a->no_image, "Do not render paths.png");
  cmd->add_flag("--quiet,-q", a->quiet, "No progress line");
  cmd->callback([a] { run(*a); });
  return cmd;
}

}  // namespace garcia::cli
