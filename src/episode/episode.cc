// run_episode: check the scenario, build the rig, run it, collect the result.
#include "episode/episode.h"

#include <algorithm>
#include <vector>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "plan/planner.h"
#include "core/log.h"
#include "episode/arena_occupancy.h"
#include "episode/catalog.h"
#include "episode/episode_collect.h"
#include "episode/episode_rig.h"
#include "episode/fd_budget.h"
#include "episode/mission_driver.h"
#include "episode/network_check.h"
#include "episode/planner_choice.h"
#include "episode/result_json.h"
#include "episode/scenario_json.h"
#include "physics/scene_builder.h"

namespace garcia::episode {

namespace fs = std::filesystem;

EpisodeRun run_episode(const Scenario& scenario, const EpisodeOptions& options) {
  const std::string models = options.models_dir.empty() ? default_models_dir() : options.models_dir;
  Catalog catalog = builtin_catalog(models);
  for (const InProcessAllocator& a : options.allocators) catalog.allocators.push_back(a.name);
  return run_episode(check_scenario_against(scenario, catalog), options);
}

EpisodeRun run_episode(const CheckedScenario& checked, const EpisodeOptions& options) {
  const std::string models = options.models_dir.empty() ? default_models_dir() : options.models_dir;
  const Scenario& scenario = checked.scenario();
  // Every robot holds its sockets for the run: raise RLIMIT_NOFILE first, or say what fits.
  ensure_fd_limit(static_cast<int>(scenario.robots.size()));
  // The planner "auto" stands for is the one that runs and that result.json records.
  Scenario s = scenario;
  {
    const auto occupancy = arena_occupancy(s.arena, models);
    const int team = static_cast<int>(s.robots.size());
    if (const std::string why = planner_choice_reason(s.planner, *occupancy, team); !why.empty()) {
      s.planner = choose_planner(s.planner, *occupancy, team);
      GARCIA_LOG(kInfo, "episode") << "planner auto: " << s.planner << ", for " << why;
    }
  }
  const std::vector<std::string> built_in = plan::planner_names();
  if (std::find(built_in.begin(), built_in.end(), s.planner) == built_in.end()) {
    throw std::invalid_argument("scenario: planner: " + scenario.planner + " chose '" + s.planner +
                                "' for arena " + s.arena +
                                ", which is not built in; name a planner from `arena list`");
  }
  Rig rig(s, options, models);  // EpisodeFailed when a port is taken or the World cannot be built
  RigRun ran;
  try {
    ran = run_rig(rig, s, options);
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const EpisodeFailed&) {
    throw;
  } catch (const std::runtime_error& e) {  // e.g. a thread that could not start
    throw EpisodeFailed(std::string("could not run: ") + e.what());
  }
  if (const std::string stuck = rig.gate.stuck(); !stuck.empty()) {
    throw EpisodeFailed("stuck: busy without progress for " +
                        std::to_string(options.stuck_after.count() / 1000) + " s of wall time:" +
                        stuck + " (lockstep waits for every robot; a run is never forced past "
                        "one, so that its result does not depend on the machine's load)");
  }
  return collect_result(s, rig, ran);
}

void write_episode_outputs(const EpisodeRun& run, const PathsImageOptions& image) {
  const Scenario& s = run.result.scenario;
  fs::create_directories(s.outputs.dir);
  write_result_json(run.result, s.outputs.dir);
  if (s.outputs.trajectories) write_trajectories_csv(run.trajectory, s.outputs.dir);
  if (s.outputs.image) {
    write_paths_png(s, run.trajectory, (fs::path(s.outputs.dir) / "paths.png").string(), image,
                    &run.result.mission);
  }
}

std::string one_line_summary(const EpisodeResult& r) {
  char buf[512];
  if (r.scenario.mission.replan != Replan::kNone) {  // tasks over time: the mission's totals
    const MissionOut& m = r.mission;
    const auto served = std::count_if(m.targets.begin(), m.targets.end(),
                                      [](const MissionTargetOut& t) { return t.served_s; });
    std::snprintf(buf, sizeof buf,
                  "%s: %zu robots, %zu targets, served %td of %zu in %d rounds, makespan %.1f s, "
                  "latency mean %.1f s (max %.1f s), %.1f s sim in %.2f s wall (%.1fx), %llu "
                  "messages, %zu collisions, %zu falls",
                  to_string(r.outcome), r.robots.size(), r.scenario.targets.size(), served,
                  m.targets.size(), m.rounds, m.makespan_s.value_or(0),
                  m.latency_mean_s.value_or(0), m.latency_max_s.value_or(0), r.sim_time_s,
                  r.wall_time_s, r.rtf, static_cast<unsigned long long>(r.messages.total),
                  r.collisions.size(), r.falls.size());
    std::string out = buf;
    if (!r.reason.empty()) out += " -- " + short_reason(r.reason);
    return out;
  }
  // Without a decision there is no chosen assignment, so no cost to set beside the optimum.
  char cost[64];
  if (r.decided) {
    std::snprintf(cost, sizeof cost, "%.2f m", r.cost.chosen_m);
  } else {
    std::snprintf(cost, sizeof cost, "n/a (no decision)");
  }
  std::snprintf(
      buf, sizeof buf,
      "%s: %zu robots, %zu targets, reached %d of %d, agreement %s, valid %s, cost %s "
      "(optimal %.2f m), %.1f s sim in %.2f s wall (%.1fx), %llu messages, %zu collisions, "
      "%zu falls",
      to_string(r.outcome), r.robots.size(), r.scenario.targets.size(), r.reached, r.with_target,
      !r.decided    ? "n/a"
      : r.agreement ? "yes"
                    : "no",
      !r.decided ? "n/a"
      : r.valid  ? "yes"
                 : "no",
      cost, r.cost.optimal_m, r.sim_time_s, r.wall_time_s, r.rtf,
      static_cast<unsigned long long>(r.messages.total), r.collisions.size(), r.falls.size());
  std::string out = buf;
  if (!r.reason.empty()) out += " -- " + short_reason(r.reason);
  return out;
}

std::string short_reason(const std::string& reason, std::size_t max_chars) {
  if (reason.size() <= max_chars) return reason;
  std::vector<std::string> clauses;
  for (std::size_t at = 0; at <= reason.size();) {
    const std::size_t end = std::min(reason.find("; ", at), reason.size());
    clauses.push_back(reason.substr(at, end - at));
    at = end + 2;
  }
  std::string out;
  std::size_t kept = 0;
  while (kept < clauses.size() &&
         (kept == 0 || out.size() + 2 + clauses[kept].size() <= max_chars)) {
    out += (kept == 0 ? "" : "; ") + clauses[kept];
    ++kept;
  }
  if (out.size() > max_chars) out = out.substr(0, max_chars) + "...";  // one long clause
  if (kept < clauses.size()) {
    out += "; ... and " + std::to_string(clauses.size() - kept) + " more";
  }
  return out + " (the full reason is in result.json)";
}

}  // namespace garcia::episode
