// `arena run [SCENARIO.json]`: one episode; without a file, the built-in default (the thesis's
// Figure 24 setup). Options override scenario fields. Writes result.json, trajectories.csv,
// messages.jsonl and paths.png into --out. Exit 0 when the episode completed (every robot
// decided and every robot with a target reached it); 3 time limit, 4 no agreement, 5 could not
// run (a port held by another program, a World that cannot be built), 6 no decision, 7 not
// reached; 1 for a bad scenario or option (the message names the field).
// --host external leaves the host to a program outside the process; --bind/--broadcast put the
// robots on any interface; --allow-hosts limits who may command them. This file only parses: the
// options become episode::ScenarioOverrides, applied and checked by the episode (overrides.h).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "cli/commands.h"
#include "cli/scenario_options.h"
#include "core/log.h"
#include "episode/catalog.h"
#include "episode/default_scenario.h"
#include "episode/episode.h"
#include "episode/field_catalog.h"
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
  bool quiet = false;                    // no progress line
  bool view = false;                     // also write replay.html
  std::string mcap;                      // also write this MCAP file ("" = none)
  std::string mcap_compression = "zstd";  // its chunk compression
};

void run(const RunArgs& a) {
  const std::string models = default_models_dir();
  episode::Scenario base =
      a.scenario.empty() ? episode::default_scenario() : episode::load_scenario_file(a.scenario);
  // No file, and --arena, --robots and --targets replace the default's whole layout: the run is
  // named after its arena (not the default's "thesis-figure-24").
  const episode::ScenarioOverrides& o = a.overrides;
  if (a.scenario.empty() && o.arena && o.robots && o.targets) base.name = *o.arena;
  const episode::CheckedScenario checked =
      episode::apply_checked(std::move(base), a.overrides, episode::builtin_catalog(models));
  const episode::Scenario& s = checked.scenario();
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
  std::optional<episode::EpisodeRun> ran;
  try {
    ran.emplace(episode::run_episode(checked, options));
  } catch (const episode::EpisodeFailed& e) {  // a valid scenario that could not run: exit 5
    progress.finish();
    throw CommandError(episode::exit_code(episode::Outcome::kFailed),
                       "episode failed: " + std::string(e.what()));
  }
  const episode::EpisodeRun& result = *ran;
  progress.finish();
  episode::write_episode_outputs(result);
  write_run_views(s.outputs.dir, a.view, a.mcap, a.mcap_compression);
  const std::string summary = episode::one_line_summary(result.result);
  std::printf("%s\n", summary.c_str());
  std::printf("outputs in %s/\n", s.outputs.dir.c_str());
  const int code = episode::exit_code(result.result.outcome);
  if (code != 0)
    throw CommandError(code, "episode " + std::string(to_string(result.result.outcome)) + ": " +
                                 episode::short_reason(result.result.reason));
}

constexpr const char* kRunHelp =
    "Run one episode: the host sets up MAP/LOC/TAR and BEGIN over loopback UDP/TCP, the "
    "robots decide and drive in MuJoCo. Without SCENARIO, the built-in default: the thesis's "
    "10x8 map, 3 robots, 4 targets (Figure 24), column-decided, thesis-grid, lockstep. Writes "
    "result.json, trajectories.csv, messages.jsonl and paths.png. Exit status: 0 completed "
    "(every robot decided and every robot with a target ended within reach_radius_m, default "
    "0.10 m, of its target cell's centre), 3 time limit, 4 no agreement, 5 failed: could not "
    "run (a UDP or TCP port held by another program, a World that cannot be built: the "
    "message names the cause), 6 no decision (a robot's decision failed: an allocator, plugin or planner threw, or it "
    "never decided), 7 not reached (every robot stopped, but one with a target is not there: "
    "the reason names it and why, e.g. a STALL against an obstacle), 1 bad scenario or option "
    "(also a robot or target in a cell an obstacle covers)";

// The options that say more than one field (the others: add_field_options).
void add_layout_options(CLI::App* cmd, RunArgs* a) {
  cmd->add_option("--allocator", a->overrides.allocator,
                  registry_help("Allocator: one of {allocators}; its params are dropped, "
                                "allocator.costs is kept; default: the scenario's, "
                                "column-decided"));
  cmd->add_option("--allocator-plugin", a->overrides.allocator_plugin,
                  "Shared library exporting a user allocator (docs/allocators.md); every robot "
                  "of the run uses it, under its own name unless --allocator names it")
      ->check(CLI::ExistingFile);
  cmd->add_option("--robots", a->overrides.robots,
                  "Place this many robots at random free cells (from the seed)")
      ->check(CLI::Range(1, 200));
  cmd->add_option("--targets", a->overrides.targets,
                  "Place this many targets at random free cells (from the seed)")
      ->check(CLI::Range(1, 10000));
  cmd->add_option(
      "--radio", a->overrides.radio,
      episode::field_at(episode::list_fields(episode::default_scenario()), "radio.model").help +
          " (radio.model, docs/radio.md); a preset sets every radio field, "
          "--radio-range, --radio-walls, --radio-capacity and --radio-drop apply "
          "over it; default: the scenario's, perfect");
  cmd->add_flag("--no-image", a->overrides.no_image, "Do not render paths.png");
}

}  // namespace

CLI::App* add_run_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("run", kRunHelp);
  auto a = std::make_shared<RunArgs>();
  // No ExistingFile check here: it would run before CLI11 reports an unknown option, so
  // `run --no-such-option 3` said "File does not exist: 3". Loading names a missing file.
  cmd->add_option("scenario", a->scenario, "Scenario JSON file (schemas/scenario.schema.json)");
  add_layout_options(cmd, a.get());
  add_field_options(cmd, &a->overrides);
  cmd->add_flag("--quiet,-q", a->quiet, "No progress line and no info log lines");
  cmd->add_flag("--view", a->view, "Also write replay.html (as `arena view` does)");
  cmd->add_option("--mcap", a->mcap, "Also write the run as this MCAP file (as `arena export`)");
  cmd->add_option("--mcap-compression", a->mcap_compression, "zstd or none")
      ->capture_default_str()
      ->check(CLI::IsMember({"zstd", "none"}));
  cmd->callback([a] { run(*a); });
  return cmd;
}

}  // namespace garcia::cli
