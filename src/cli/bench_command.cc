#include "cli/commands.h"

namespace garcia::cli {

CLI::App* add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand(
      "bench", "Measure speed and memory (physics, net, allocators, render, episode)");
  bench->require_subcommand(1);
  return bench;
}

}  // namespace garcia::cli
