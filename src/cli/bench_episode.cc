// `arena bench episode`: wall time and real-time factor of an episode (default: the built-in
// default scenario in lockstep), repeated; target >= 20x real time in lockstep.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "episode/default_scenario.h"
#include "episode/episode.h"
#include "episode/scenario_json.h"

namespace garcia::cli {

namespace {

struct BenchArgs {
  std::string scenario;  // empty: the default
  int repeat = 3;        // runs
  int udp_port = 8025;   // ports of the runs
  int tcp_port = 8100;
  bool write_outputs = false;  // also write the files (result.json, paths.png...) each run
  std::string out = "bench-episode-out";
};

void bench(const BenchArgs& a) {
  episode::Scenario s =
      a.scenario.empty() ? episode::default_scenario() : episode::load_scenario_file(a.scenario);
  s.network.udp_port = a.udp_port;
  s.network.tcp_port = a.tcp_port;
  s.outputs.dir = a.out;
  s.outputs.messages = a.write_outputs;
  std::vector<double> walls, rtfs;
  std::printf("bench episode: %s, %zu robots, %zu targets, %s, %s, %s clock\n", s.name.c_str(),
              s.robots.size(), s.targets.size(), s.allocator.name.c_str(), s.planner.c_str(),
              episode::to_string(s.clock.mode));
  for (int i = 0; i < a.repeat; ++i) {
    const episode::EpisodeRun run = episode::run_episode(s);
    if (a.write_outputs) episode::write_episode_outputs(run);
    const episode::EpisodeResult& r = run.result;
    std::printf("  run %d: %s, %.2f s sim in %.3f s wall = %.1fx real time, decision %.3f s sim\n",
                i + 1, episode::to_string(r.outcome), r.sim_time_s, r.wall_time_s, r.rtf,
                r.decision.sim_time_s);
    walls.push_back(r.wall_time_s);
    rtfs.push_back(r.rtf);
  }
  std::sort(walls.begin(), walls.end());
  std::sort(rtfs.begin(), rtfs.end());
  const std::size_t mid = walls.size() / 2;
  std::printf(
      "median: %.3f s wall, %.1fx real time (min %.1fx, max %.1fx); target >= 20x in lockstep\n",
      walls[mid], rtfs[mid], rtfs.front(), rtfs.back());
}

}  // namespace

CLI::App* add_bench_episode_command(CLI::App& bench_parent) {
  CLI::App* cmd = bench_parent.add_subcommand(
      "episode", "Wall time and real-time factor of an episode (default scenario, lockstep)");
  auto a = std::make_shared<BenchArgs>();
  cmd->add_option("scenario", a->scenario, "Scenario JSON file; default: the built-in default")
      ->check(CLI::ExistingFile);
  cmd->add_option("--repeat", a->repeat, "Runs")->capture_default_str()->check(CLI::Range(1, 1000));
  cmd->add_option("--udp-port", a->udp_port, "UDP port")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  cmd->add_option("--tcp-port", a->tcp_port, "TCP port")
      ->capture_default_str()
      ->check(CLI::Range(1, 65535));
  cmd->add_flag("--write-outputs", a->write_outputs,
                "Also write result.json, trajectories.csv, messages.jsonl and paths.png each run");
  cmd->add_option("--out", a->out, "Output directory for --write-outputs")->capture_default_str();
  cmd->callback([a] { bench(*a); });
  return cmd;
}

}  // namespace garcia::cli
