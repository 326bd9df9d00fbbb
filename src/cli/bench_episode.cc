// `arena bench episode`: one episode (default: the built-in default scenario in lockstep; with
// --robots N: N robots and N targets on open-40x40 deciding with hungarian), repeated, and per
// run its figures: wall time of the decision (first BEGIN to the last robot's decision) and of
// the episode, simulated time, real-time factor, messages (by type), and the process's peak
// threads, open file descriptors and resident memory (sampled every 10 ms).
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/scenario_options.h"
#include "core/process_stats.h"
#include "episode/catalog.h"
#include "episode/default_scenario.h"
#include "episode/episode.h"
#include "episode/overrides.h"
#include "episode/scenario_json.h"
#include "physics/scene_builder.h"

namespace garcia::cli {

namespace {

constexpr const char* kScaleArena = "open-40x40";     // --robots without --arena
constexpr const char* kScaleAllocator = "hungarian";  // --robots without --allocator

struct BenchArgs {
  std::string scenario;                  // empty: the default
  episode::ScenarioOverrides overrides;  // --robots, --targets, --arena, --allocator, ...
  int repeat = 3;                        // runs
  int udp_port = 8025;                   // ports of the runs
  int tcp_port = 8100;
  bool write_outputs = false;  // also write the files (result.json, paths.png...) each run
  std::string out = "bench-episode-out";
};

// The scenario of the bench: the file or default, the scale defaults, then the overrides.
episode::Scenario bench_scenario(const BenchArgs& a) {
  episode::ScenarioOverrides o = a.overrides;
  if (o.robots) {
    if (!o.targets) o.targets = *o.robots;
    if (a.scenario.empty() && !o.arena) o.arena = kScaleArena;
    if (!o.allocator && !o.allocator_plugin) o.allocator = kScaleAllocator;
  }
  o.udp_port = a.udp_port;
  o.tcp_port = a.tcp_port;
  o.out = a.out;
  episode::Scenario base =
      a.scenario.empty() ? episode::default_scenario() : episode::load_scenario_file(a.scenario);
  if (a.scenario.empty() && o.arena && o.robots && o.targets) base.name = *o.arena;
  episode::Scenario s =
      episode::apply_overrides(std::move(base), o, episode::builtin_catalog(default_models_dir()));
  s.outputs.messages = a.write_outputs;
  return s;
}

// "59100 Q.PREFC, 9900 Q.WHERE, ..." largest first.
std::string by_type(const episode::EpisodeResult& r) {
  std::vector<std::pair<long long, std::string>> v;
  for (const auto& [type, n] : r.messages.by_type) v.emplace_back(n, type);
  std::sort(v.begin(), v.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first > y.first : x.second < y.second;
  });
  std::string out;
  for (const auto& [n, type] : v) out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + type;
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void bench(const BenchArgs& a) {
  const episode::Scenario s = bench_scenario(a);
  std::printf("bench episode: %s, %zu robots, %zu targets, %s, %s, %s clock\n", s.name.c_str(),
              s.robots.size(), s.targets.size(), s.allocator.name.c_str(), s.planner.c_str(),
              episode::to_string(s.clock.mode));
  std::vector<double> walls, rtfs, decisions;
  for (int i = 0; i < a.repeat; ++i) {
    reset_peak_rss();  // each run's own peak (where the kernel allows it)
    PeakSampler sampler(std::chrono::milliseconds(10));
    const episode::EpisodeRun run = episode::run_episode(s);
    const ProcessPeaks peaks = sampler.stop();
    if (a.write_outputs) episode::write_episode_outputs(run);
    const episode::EpisodeResult& r = run.result;
    // A run cut off before every robot decided has no decision time to report.
    const bool decided = r.decided && r.decision.wall_time_s > 0;
    char decision[96];
    if (decided) {
      std::snprintf(decision, sizeof decision, "decision %.3f s wall (%.3f s sim)",
                    r.decision.wall_time_s, r.decision.sim_time_s);
    } else {
      std::snprintf(decision, sizeof decision, "no decision (not every robot decided)");
    }
    std::printf(
        "  run %d: %s; %s; episode %.3f s wall for %.2f s sim = "
        "%.2fx real time; %llu messages (%s); peak %d threads, %d open fds, %.0f MB resident; "
        "%llu watchdog fires\n",
        i + 1, episode::to_string(r.outcome), decision, r.wall_time_s, r.sim_time_s, r.rtf, static_cast<unsigned long long>(r.messages.total),
        by_type(r).c_str(), peaks.threads - 1, peaks.fds, peaks.rss_mb,
        static_cast<unsigned long long>(r.watchdog_fires));
    std::fflush(stdout);
    walls.push_back(r.wall_time_s);
    rtfs.push_back(r.rtf);
    if (decided) decisions.push_back(r.decision.wall_time_s);
  }
  char decision[64] = "no decision";
  if (!decisions.empty()) {
    std::snprintf(decision, sizeof decision, "decision %.3f s wall (%zu of %d runs decided)",
                  median(decisions), decisions.size(), a.repeat);
  }
  std::printf(
      "median: %s, episode %.3f s wall, %.2fx real time (min %.2fx, "
      "max %.2fx)\n",
      decision, median(walls), median(rtfs), *std::min_element(rtfs.begin(), rtfs.end()),
      *std::max_element(rtfs.begin(), rtfs.end()));
}

}  // namespace

CLI::App* add_bench_episode_command(CLI::App& bench_parent) {
  CLI::App* cmd = bench_parent.add_subcommand(
      "episode",
      "Wall time of the decision and of the whole episode, real-time factor, messages and the "
      "process's peak threads, open files and memory, per run (default scenario, lockstep; "
      "--robots N: N robots and N targets on open-40x40 deciding with hungarian)");
  auto a = std::make_shared<BenchArgs>();
  cmd->add_option("scenario", a->scenario, "Scenario JSON file; default: the built-in default")
      ->check(CLI::ExistingFile);
  cmd->add_option("--robots", a->overrides.robots,
                  "Robots at random free cells (from the seed); also sets --targets to the same "
                  "number, and --arena open-40x40 and --allocator hungarian unless given")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--targets", a->overrides.targets, "Targets at random free cells")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--allocator", a->overrides.allocator,
                  registry_help("Allocator: one of {allocators}"));
  add_field_options(cmd, &a->overrides,
                    {"--arena", "--planner", "--tiles", "--physics-threads", "--seed",
                     "--time-limit", "--control-key"});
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
