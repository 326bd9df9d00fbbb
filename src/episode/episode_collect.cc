#include "episode/episode_collect.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "core/log.h"
#include "episode/assignment_cost.h"
#include "episode/mission_json.h"
#include "episode/mission_optimum.h"
#include "episode/mission_result.h"
#include "episode/motion_outcome.h"
#include "episode/radio_result.h"
#include "episode/records_json.h"

namespace garcia::episode {

namespace {

// "robot 1 (127.0.0.11): decision failed: <why>; ..." for every robot whose last round
// failed, "" when none did.
std::string describe_failed(const std::vector<RobotOut>& robots) {
  std::string out;
  for (const RobotOut& r : robots) {
    if (r.decision_outcome != "failed") continue;
    out += (out.empty() ? "" : "; ") + ("robot " + std::to_string(r.index) + " (" + r.address +
                                        "): decision failed: " + r.decision_detail);
  }
  return out;
}

// "robot 0 (127.0.0.11): <detail>; ..." for every robot whose last round ended without its
// allocator converging (Appendix C's robots would still be looping), "" when none did.
std::string describe_not_converged(const std::vector<RobotOut>& robots) {
  std::string out;
  for (const RobotOut& r : robots) {
    if (r.decision_outcome != "not-converged") continue;
    out += (out.empty() ? "" : "; ") +
           ("robot " + std::to_string(r.index) + " (" + r.address + "): " + r.decision_detail);
  }
  return out;
}

// "robot 2 (127.0.0.12): never decided; ..." for every robot without a decision record.
std::string describe_undecided(const std::vector<RobotOut>& robots) {
  std::string out;
  for (const RobotOut& r : robots) {
    if (!r.decision_outcome.empty()) continue;
    out += (out.empty() ? "" : "; ") +
           ("robot " + std::to_string(r.index) + " (" + r.address + "): never decided");
  }
  return out;
}

// "robot 0 (127.0.0.10): QUIT from 127.0.0.2 at 2.03 s; robot 2 (127.0.0.12): failed at 5.00 s,
// no recover event" for every robot that quit or failed for good; "" when none did.
std::string describe_gone(const std::vector<agents::AgentResult>& results, const Rig& rig) {
  std::string out;
  const std::vector<std::optional<double>> failed = rig.mission->failed_s();
  char at[32];
  for (std::size_t i = 0; i < results.size(); ++i) {
    const agents::AgentResult& ar = results[i];
    const std::string who = "robot " + std::to_string(i) + " (" + rig.addresses[i] + "): ";
    if (ar.quit) {
      std::snprintf(at, sizeof at, "%.2f", ar.quit_s);
      out += (out.empty() ? "" : "; ") + who + "QUIT from " + ar.quit_from + " at " + at + " s";
    } else if (rig.mission->failed_for_good(static_cast<int>(i)) && failed[i]) {
      std::snprintf(at, sizeof at, "%.2f", *failed[i]);
      out += (out.empty() ? "" : "; ") + who + "failed at " + at + " s, no recover event";
    }
  }
  return out;
}

// True when robot `r` has no decision that derived an assignment (none, or one QUIT cut short).
bool undecided(const RobotOut& r) {
  return r.decision_outcome.empty() || r.decision_outcome == "quit";
}

// `a` and `b` joined by "; " (either may be empty).
std::string join(const std::string& a, const std::string& b) {
  return a.empty() ? b : b.empty() ? a : a + "; " + b;
}

// Behaviours of every round of `ar` that ran and ended other than NORMAL.
int count_stops(const agents::AgentResult& ar) {
  int stops = 0;
  for (const agents::DecisionRecord& d : ar.decisions) {
    for (const BehaviorResult& b : d.behaviours) {
      stops += b.started >= 0 && b.status != BehaviorStatus::kNormal ? 1 : 0;
    }
  }
  return stops;
}

// The cell robot `robot` stood in at sim time `at_s` (the first sample from then on), or
// `fallback` when nothing was sampled.
Cell cell_at(const std::vector<garcia::TrajectorySample>& samples, const maps::GridSpec& grid, int robot,
             double at_s, Cell fallback) {
  for (const garcia::TrajectorySample& t : samples) {
    if (t.robot == robot && to_seconds(t.time) >= at_s) return grid.cell_of(t.truth.x, t.truth.y);
  }
  return fallback;
}

// The whole assignment as one robot derived it, indexed by scenario robot index.
std::vector<TargetChoice> view_of(const agents::DecisionRecord& d,
                                  const std::vector<std::string>& addresses) {
  std::vector<TargetChoice> view(addresses.size());
  for (std::size_t row = 0; row < d.robots.size() && row < d.assignment.size(); ++row) {
    const auto it = std::find(addresses.begin(), addresses.end(), d.robots[row]);
    if (it == addresses.end()) continue;
    const int t = d.assignment[row];
    view[static_cast<std::size_t>(it - addresses.begin())] =
        t >= 0 ? TargetChoice(t) : std::nullopt;
  }
  return view;
}

std::string describe_sharing(const std::vector<TargetChoice>& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t k = i + 1; k < a.size(); ++k) {
      if (a[i] && a[k] && *a[i] == *a[k]) {
        return "assignment invalid: target " + std::to_string(*a[i]) + " held by robots " +
               std::to_string(i) + " and " + std::to_string(k);
      }
    }
  }
  return "";
}

}  // namespace

namespace {

// What the robots' last decisions add up to.
struct Tally {
  int idle = 0;     // robots idle again after their last decision (motion ended)
  int decided = 0;  // robots whose last round derived an assignment and did not fail
  double first_begin = -1, last_decided = -1;
  double first_begin_wall = -1, last_decided_wall = -1;  // steady clock, decision.wall_time_s
  int iterations = 0;
};

// Robot i's record: where it started and ended, what it aimed at, its decision; adds its last
// decision to `t`, its view to `views`, its repeats to `res` (and, under an external host,
// where the host's LOC placed it and the host's targets to res->scenario).
RobotOut collect_robot(const Scenario& s, Rig& rig, int i, const agents::AgentResult& ar,
                       EpisodeResult* res, Tally* t,
                       std::vector<std::vector<TargetChoice>>* views) {
  World& world = *rig.world;
  const maps::GridSpec grid = world.grid();
  const bool external = rig.host_options.external;
  const std::vector<std::string>& addresses = rig.addresses;
  const bool mission = is_mission(s);
  // A mission that replans keeps the scenario's targets as the ground truth, whoever hosts:
  // the tracker judges them, and an external host's later TARs list only the open ones.
  const bool replans = s.mission.replan != Replan::kNone;
  RobotOut ro;
  ro.index = i;
  ro.address = addresses[static_cast<std::size_t>(i)];
  ro.start = s.robots[static_cast<std::size_t>(i)].cell;
  ro.facing = s.robots[static_cast<std::size_t>(i)].facing;
  const Pose2 p = world.true_pose(i);
  ro.final_pose = {p.x, p.y, p.yaw};
  const Pose2 o = world.hardware(i).odometry();
  ro.final_odometry = {o.x, o.y, o.yaw};
  ro.path_length_m = world.path_length(i);
  ro.stops = count_stops(ar);
  for (const agents::DecisionRecord& d : ar.decisions) ro.replans += d.replans;
  if (ar.decisions.empty()) return ro;
  const agents::DecisionRecord& d = ar.decisions.back();
  t->idle += d.motion_end_s >= 0 ? 1 : 0;
  t->decided += d.outcome != "failed" && d.decided_s >= 0 ? 1 : 0;
  if (mission && (!external || replans) && d.own_target >= 0) {
    // A mission round's TAR lists the open targets only: name the scenario's index.
    const int j = scenario_target(s, d);
    if (j >= 0) {
      ro.target = j;
      ro.target_cell = s.targets[static_cast<std::size_t>(j)];
      const maps::Point2 c = grid.cell_center(ro.target_cell->row, ro.target_cell->col);
      ro.distance_to_target_m = std::hypot(p.x - c.x, p.y - c.y);
    }
  } else if (d.own_target >= 0) {
    ro.target = d.own_target;
    const std::vector<Cell> targets = external ? d.targets : s.targets;
    if (static_cast<std::size_t>(d.own_target) < targets.size()) {
      ro.target_cell = targets[static_cast<std::size_t>(d.own_target)];
      const maps::Point2 c = grid.cell_center(ro.target_cell->row, ro.target_cell->col);
      ro.distance_to_target_m = std::hypot(p.x - c.x, p.y - c.y);
    }
  }
  ro.view = view_of(d, addresses);
  views->push_back(ro.view);
  if (d.motion_end_s >= 0) ro.arrival_s = d.motion_end_s;
  // Every behaviour it ran, over every round (a mission's STOPs show as ABORT in the
  // rounds they cut short), in order.
  for (const agents::DecisionRecord& each : ar.decisions) {
    for (const BehaviorResult& b : each.behaviours) ro.behaviours.push_back(behaviour_out(b));
  }
  if (d.begin_s >= 0 && (t->first_begin < 0 || d.begin_s < t->first_begin)) {
    t->first_begin = d.begin_s;
  }
  if (external) {
    // The host's LOC placed the robot: its start is where it stood at BEGIN (a mission's
    // first), and the targets of a one-shot run are the host's TAR list (cost and
    // paths.png use them).
    const double begin_s = replans ? ar.decisions.front().begin_s : d.begin_s;
    ro.start = cell_at(world.trajectory(), grid, i, begin_s, ro.start);
    if (!replans && res->scenario.targets != d.targets && !d.targets.empty()) {
      res->scenario.targets = d.targets;
    }
    res->scenario.robots[static_cast<std::size_t>(i)].cell = ro.start;
  }
  t->last_decided = std::max(t->last_decided, d.decided_s);
  if (d.begin_wall_s >= 0 && (t->first_begin_wall < 0 || d.begin_wall_s < t->first_begin_wall)) {
    t->first_begin_wall = d.begin_wall_s;
  }
  t->last_decided_wall = std::max(t->last_decided_wall, d.decided_wall_s);
  t->iterations = std::max(t->iterations, d.iterations);
  ro.decision_outcome = d.outcome;
  ro.decision_detail = d.detail;
  ro.pulled_in = d.pulled_in;
  res->decision.where_repeats += d.where_repeats;
  res->decision.what_repeats += d.what_repeats;
  res->decision.pulled_in += d.pulled_in ? 1 : 0;
  return ro;
}

// The tap's counters: messages sent (and bytes), dropped, rejected, by type and transport.
void collect_messages(const Rig& rig, EpisodeResult* res) {
  const net::TapCounters tc = rig.tap->counters();
  auto count = [&](const std::map<std::string, net::TapCount>& m, const char* k) {
    const auto it = m.find(k);
    return it == m.end() ? net::TapCount{} : it->second;
  };
  res->messages.total = count(tc.by_verdict, "sent").messages;
  res->messages.bytes = count(tc.by_verdict, "sent").bytes;
  res->messages.dropped = count(tc.by_verdict, "dropped").messages;
  res->messages.rejected = count(tc.by_verdict, "rejected").messages;
  if (rig.host_options.auth.mode != net::AuthMode::kOff) {  // keyed runs only
    AuthOut a;
    a.mode = net::auth_mode_name(rig.host_options.auth.mode);
    a.refused = count(tc.by_verdict, "refused").messages;
    a.untagged = count(tc.by_verdict, "untagged").messages;
    for (const auto& [k, v] : tc.by_refusal) a.refused_by[k] = v.messages;
    res->messages.auth = a;
  }
  for (const auto& [k, v] : tc.by_type) res->messages.by_type[k] = v.messages;
  for (const auto& [k, v] : tc.by_transport) res->messages.by_transport[k] = v.messages;
}

// The World's ground truth: collisions, falls, the sampled trajectories and what they say of
// each robot's motion.
void collect_ground_truth(const World& world, EpisodeRun* run) {
  EpisodeResult& res = run->result;
  for (const CollisionEvent& c : world.collisions()) {
    res.collisions.push_back({to_seconds(c.time), c.robot_name, c.other});
  }
  for (const FallEvent& f : world.falls()) res.falls.push_back({to_seconds(f.time), f.robot_name});
  for (const auto& t : world.trajectory()) {
    run->trajectory.push_back({to_seconds(t.time), t.robot, t.truth.x, t.truth.y, t.truth.yaw,
                               t.odometry.x, t.odometry.y, t.odometry.yaw});
  }
  fill_motion_outcomes(&res, run->trajectory);
}

// The mission block: served targets, makespan, latency, waste, the optimum.
void collect_mission(const Scenario& s, const Rig& rig,
                     const std::vector<agents::AgentResult>& results, EpisodeRun* run) {
  EpisodeResult& res = run->result;
  const MissionTracker tracker = rig.mission->tracker();
  MissionInputs mi;
  mi.scenario = &s;
  mi.agents = results;
  mi.targets = tracker.targets();
  mi.trajectory = &run->trajectory;
  for (int i = 0; i < static_cast<int>(rig.agents.size()); ++i) {
    mi.path_length_m.push_back(rig.world->path_length(i));
  }
  mi.end_s = res.sim_time_s;
  mi.failed_s = rig.mission->failed_s();
  mi.interruptions = rig.mission->interruptions();
  mi.failed_for_s = rig.mission->failed_for_s(mi.end_s);
  mi.messages = res.messages.total;
  res.mission = mission_out(mi);
  res.mission.optimum = mission_optimum(s, results);
}

// A mission's outcome: it ends by its targets (every one served or cancelled) or the time
// limit; under an external host by QUIT, and the tracker says whether that was the end.
void judge_mission(const Scenario& s, const Rig& rig, bool completed, EpisodeResult* res) {
  const bool external = rig.host_options.external;
  const MissionTracker tracker = rig.mission->tracker();
  if (completed && (!external || tracker.all_done())) {
    res->outcome = Outcome::kCompleted;
    res->reason = external ? "ended by QUIT from the external host" : "";
  } else if (completed) {
    res->outcome = Outcome::kNotReached;
    res->reason = "the external host sent QUIT with " + tracker.describe_open();
  } else {
    res->outcome = Outcome::kTimeLimit;
    res->reason = "time limit of " + std::to_string(s.time_limit_s) +
                  " s reached: " + tracker.describe_open();
  }
}

// A one-shot run's outcome, first reason first: the time limit, robots an external host left
// undecided, failed or undecided rounds, disagreement, rounds that never converged, robots
// short of their targets; else completed.
void judge_one_shot(const Scenario& s, const Rig& rig, bool completed, const Tally& t,
                    std::size_t views, EpisodeResult* res) {
  const bool external = rig.host_options.external;
  const int n = static_cast<int>(rig.agents.size());
  if (!completed) {
    res->outcome = Outcome::kTimeLimit;
    int quit = 0;
    for (auto& a : rig.agents) quit += a->result().quit ? 1 : 0;
    res->reason = "time limit of " + std::to_string(s.time_limit_s) + " s reached with " +
                  std::to_string(t.idle) + " of " + std::to_string(n) +
                  " robots idle after a decision" +
                  (external ? ", " + std::to_string(quit) + " quit by the external host" : "");
  } else if (external && static_cast<int>(views) < n) {
    // A robot that never decided: no decision, whoever ended the run (not no_agreement: nobody
    // disagreed).
    std::string who;
    for (const RobotOut& r : res->robots) {
      if (!r.decision_outcome.empty() && r.decision_outcome != "quit") continue;
      who += (who.empty() ? ": " : "; ") +
             ("robot " + std::to_string(r.index) + " (" + r.address + ") " +
              (r.decision_outcome.empty() ? "never decided" : "quit mid-decision"));
    }
    res->outcome = Outcome::kNoDecision;
    res->reason = "the external host sent QUIT before every robot decided (" +
                  std::to_string(views) + " of " + std::to_string(n) + ")" + who;
  } else if (const std::string failed =
                 join(describe_failed(res->robots), describe_undecided(res->robots));
             !failed.empty()) {
    res->outcome = Outcome::kNoDecision;
    res->reason = failed;
  } else if (!res->agreement) {
    res->outcome = Outcome::kNoAgreement;
    res->reason = "the robots derived different assignments (see robots[].view)";
  } else if (const std::string stuck = describe_not_converged(res->robots); !stuck.empty()) {
    res->outcome = Outcome::kNoDecision;
    res->reason = stuck;
  } else if (const std::string unreached = describe_not_reached(*res); !unreached.empty()) {
    res->outcome = Outcome::kNotReached;
    const std::string sharing = describe_sharing(res->assignment);
    res->reason = unreached + (sharing.empty() ? "" : "; " + sharing);
  } else {
    res->outcome = Outcome::kCompleted;
    res->reason = describe_sharing(res->assignment);
    if (external) {
      res->reason = "ended by QUIT from the external host" +
                    (res->reason.empty() ? std::string() : "; " + res->reason);
    }
  }
}

// The run ended early because every robot had finished (quit, or failed with no recover event
// to come) as `gone` says: a mission is completed or not reached by its targets; a one-shot run
// of the built-in host with a robot that never decided has no decision. False when neither
// applies (the ordinary judges decide, and the caller prefixes the reason).
bool judge_all_finished(const Rig& rig, bool replans, const std::string& ended_at,
                        const std::string& gone, EpisodeResult* res) {
  if (gone.empty()) return false;
  if (replans) {
    const MissionTracker tracker = rig.mission->tracker();
    res->outcome = tracker.all_done() ? Outcome::kCompleted : Outcome::kNotReached;
    res->reason = ended_at + gone + (tracker.all_done() ? "" : "; " + tracker.describe_open());
    return true;
  }
  if (rig.host_options.external ||
      std::none_of(res->robots.begin(), res->robots.end(), undecided)) {
    return false;
  }
  // The built-in host's run, ended because every robot quit (a QUIT from elsewhere) or failed
  // before every one decided: no decision, with who and when.
  res->outcome = Outcome::kNoDecision;
  std::string who;
  for (const RobotOut& r : res->robots) {
    if (!undecided(r)) continue;
    who += (who.empty() ? "" : ", ") + std::to_string(r.index);
  }
  res->reason = ended_at + gone + "; never decided: robot " + who;
  return true;
}

}  // namespace

EpisodeRun collect_result(const Scenario& s, Rig& rig, const RigRun& ran) {
  World& world = *rig.world;
  const maps::GridSpec grid = world.grid();
  const int n = static_cast<int>(rig.agents.size());
  const double wall_s = ran.wall_s;

  EpisodeRun run;
  EpisodeResult& res = run.result;
  res.scenario = s;
  res.sim_time_s = world.clock().now_s();
  res.wall_time_s = wall_s;
  res.rtf = wall_s > 0 ? res.sim_time_s / wall_s : 0;
  res.watchdog_fires = rig.gate.stats().watchdog_fires;
  if (const TileSet* tiles = world.tiles()) {
    const TileStats ts = tiles->stats();
    res.physics.tiles = ts.tiles;
    res.physics.layout = tiles->layout().describe();
    res.physics.handovers = ts.handovers;
    res.physics.regrown = ts.regrown;
  }

  std::vector<agents::AgentResult> results;
  std::vector<std::vector<TargetChoice>> views;
  Tally t;
  for (int i = 0; i < n; ++i) {
    const agents::AgentResult ar = rig.agents[static_cast<std::size_t>(i)]->result();
    results.push_back(ar);
    RobotOut ro = collect_robot(s, rig, i, ar, &res, &t, &views);
    res.assignment.push_back(ro.target);
    res.robots.push_back(std::move(ro));
  }
  res.agreement =
      static_cast<int>(views.size()) == n &&
      std::all_of(views.begin(), views.end(), [&](const auto& v) { return v == views[0]; });
  res.valid = static_cast<int>(views.size()) == n && no_target_twice(res.assignment);
  res.decided = t.decided == n;
  res.decision.iterations = t.iterations;
  if (rig.host) res.decision.host_resends = rig.host->snapshot().resends();
  res.decision.sim_time_s =
      t.first_begin >= 0 && t.last_decided >= t.first_begin ? t.last_decided - t.first_begin : 0;
  // From the first robot's BEGIN to the last robot's decision, on the wall clock.
  res.decision.wall_time_s = t.first_begin_wall >= 0 && t.last_decided_wall >= t.first_begin_wall
                                 ? t.last_decided_wall - t.first_begin_wall
                                 : 0;
  res.cost = assignment_cost(res.scenario, grid, res.assignment, rig.occupancy.get());
  collect_messages(rig, &res);
  res.radio = radio_out(s, results, rig.addresses, rig.tap->counters());  // null: perfect
  collect_ground_truth(world, &run);
  collect_mission(s, rig, results, &run);
  // Every robot quit or failed for good before the run completed: the run ended then, and says
  // why (not at the time limit).
  const std::string gone = ran.all_finished ? describe_gone(results, rig) : "";
  char ended_at[96];
  std::snprintf(ended_at, sizeof ended_at, "every robot had finished at %.2f s: ", res.sim_time_s);
  const bool replans = s.mission.replan != Replan::kNone;
  if (judge_all_finished(rig, replans, ended_at, gone, &res)) {
  } else if (replans) {
    judge_mission(s, rig, ran.completed, &res);
  } else {
    judge_one_shot(s, rig, ran.completed, t, views.size(), &res);
  }
  if (!gone.empty() && res.reason.rfind(ended_at, 0) != 0) {
    res.reason = join(ended_at + gone, res.reason);
  }
  if (res.watchdog_fires > 0) {
    GARCIA_LOG(kWarn, "episode") << "the lockstep watchdog fired " << res.watchdog_fires
                                 << " times: this run may not be reproducible";
  }
  return run;
}

}  // namespace garcia::episode
