// arena: the garcia-arena command line. Subcommands are registered here, in one list.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli/commands.h"
#include "core/data_dir.h"
#include "core/log.h"

int main(int argc, char** argv) {
  CLI::App app{
      "garcia-arena: a MuJoCo testbed for multi-robot task allocation with simulated Acroname "
      "Garcia robots speaking the 2008 thesis protocol.\nRun 'arena <command> --help' for the "
      "options of a command."};
  app.require_subcommand(1);
  app.set_version_flag(
      "--version", [] { return garcia::version_text(); },
      "Print the version and the data directory (models, arenas, scenarios) it reads, then exit");
  std::string level = "info";
  app.add_option("--log-level", level, "debug, info, warn, error or off")
      ->capture_default_str()
      ->check(CLI::IsMember({"debug", "info", "warn", "error", "off"}));
  app.parse_complete_callback([&] {
    garcia::LogLevel l;
    if (garcia::parse_log_level(level, &l)) garcia::set_log_level(l);
  });

  // --- the registration list ---
  [[maybe_unused]] CLI::App* bench = garcia::cli::add_bench_command(app);
  garcia::cli::add_demo_command(app);
  garcia::cli::add_bench_physics_command(*bench);
  garcia::cli::add_allocate_command(app);
  garcia::cli::add_bench_alloc_command(*bench);
  garcia::cli::add_bench_net_command(*bench);
  garcia::cli::add_bench_render_command(*bench);
  garcia::cli::add_agent_command(app);
  garcia::cli::add_run_command(app);
  CLI::App* sweep = garcia::cli::add_sweep_command(app);
  garcia::cli::add_sweep_collect_command(*sweep);
  garcia::cli::add_sweep_resume_command(*sweep);
  garcia::cli::add_render_command(app);
  garcia::cli::add_report_command(app);
  garcia::cli::add_view_command(app);
  garcia::cli::add_export_command(app);
  garcia::cli::add_list_command(app);
  garcia::cli::add_bench_episode_command(*bench);
  garcia::cli::add_controller_command(app);
  garcia::cli::add_rogue_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; any other parse error is bad input: CLI11 prints what is
    // wrong and the documented status is 1 (not CLI11's internal codes).
    const int code = app.exit(e);
    return code == 0 ? 0 : 1;
  } catch (const garcia::cli::CommandError& e) {
    std::fprintf(stderr, "arena: %s\n", e.what());
    return e.exit_code();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arena: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
