#include "plan/prioritized_planner.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "maps/compass.h"
#include "plan/astar_planner.h"
#include "plan/grid_search.h"
#include "plan/reservation_table.h"
#include "plan/space_time_search.h"
#include "core/ipv4.h"

namespace garcia::plan {

namespace {

// One member as the planner sees it.
struct Robot {
  const TeamMember* m = nullptr;
  double yaw = 0;           // real heading at the start
  bool has_target = false;  // a valid target index
  Cell target;         // when has_target
  bool stays = false;       // no target, already on it, or no path on the map at all
  Plan alone;               // its astar plan on the map alone (also the fallback)
};

// Priority: addresses ascending as IPv4 numbers; equal addresses (bad input) by cells, so the
// order never depends on the order of the members.
bool before(const Robot& a, const Robot& b) {
  if (a.m->address != b.m->address) return address_less(a.m->address, b.m->address);
  if (a.m->start != b.m->start) {
    return std::pair(a.m->start.row, a.m->start.col) < std::pair(b.m->start.row, b.m->start.col);
  }
  return a.m->target < b.m->target;
}

// The astar plan as back-to-back timed actions (a fallback robot's schedule).
std::vector<TimedAction> schedule(const Plan& p, Cell start, double yaw,
                                  const MotionTiming& timing, double square) {
  std::vector<TimedAction> out;
  Cell at = start;
  int t = 0;
  for (const MotionStep& s : p.steps) {
    TimedAction a;
    a.from = at;
    a.begin = t;
    a.value = s.value;
    if (s.kind == BehaviorKind::kPivot) {
      yaw += s.value;
      a.kind = TimedAction::Kind::kPivot;
      a.seconds = timing.pivot_seconds(s.value);
      a.end = t + std::max(1, timing.slots(a.seconds));
    } else if (s.kind == BehaviorKind::kMove) {
      a.kind = TimedAction::Kind::kMove;
      a.heading = heading_of(maps::yaw_to_dir(yaw));
      a.cells = static_cast<int>(std::lround(s.value / step_metres(a.heading, square)));
      a.seconds = timing.move_seconds(s.value);
      a.end = t + timing.run(a.cells, a.heading % 2 == 1).slots;
      at = {at.row + a.cells * maps::kMoveDRow[static_cast<size_t>(a.heading)],
            at.col + a.cells * maps::kMoveDCol[static_cast<size_t>(a.heading)]};
    } else {
      a.kind = TimedAction::Kind::kWait;
      a.seconds = s.value;
      a.end = t + timing.slots(s.value);
    }
    out.push_back(a);
    t = a.end;
  }
  return out;
}

// Enters a robot's schedule in the table and keeps its last cell taken from its arrival on.
void reserve(ReservationTable& table, const MoveRules& rules, const MotionTiming& timing,
             const std::vector<TimedAction>& actions, Cell end, int arrival) {
  for (const TimedAction& a : actions) {
    for (const Covered& c : timing.covered(a)) {
      if (rules.inside(c.cell)) table.reserve(rules.index(c.cell), c.begin, c.end);
    }
  }
  table.hold(rules.index(end), arrival);
}

// The plan a robot follows: its actions as behaviours, each drive or pivot followed by a wait
// for the rest of its last slot (so that the robot keeps to the schedule), trailing waits cut.
Plan plan_of(const std::vector<TimedAction>& actions, Cell start, double yaw,
             const MotionTiming& timing) {
  Plan out;
  out.cells.push_back(start);
  double wait = 0;
  for (const TimedAction& a : actions) {
    if (a.kind == TimedAction::Kind::kWait) {
      wait += a.seconds;
      continue;
    }
    if (wait > 1e-9) out.steps.push_back({BehaviorKind::kWheels, wait});
    if (a.kind == TimedAction::Kind::kPivot) {
      out.steps.push_back({BehaviorKind::kPivot, a.value});
      yaw += a.value;
    } else {
      out.steps.push_back({BehaviorKind::kMove, a.value});
      for (int j = 1; j <= a.cells; ++j) {
        out.cells.push_back({a.from.row + j * maps::kMoveDRow[static_cast<size_t>(a.heading)],
                             a.from.col + j * maps::kMoveDCol[static_cast<size_t>(a.heading)]});
      }
    }
    wait = (a.end - a.begin) * timing.slot_s() - a.seconds;
  }
  out.end_yaw = maps::wrap_angle(yaw);
  return out;
}

void validate_team(const TeamPlanRequest& t) {
  if (!(t.speed_mps > 0) || !(t.accel_mps2 > 0)) {
    throw std::invalid_argument("prioritized: speed and acceleration must be > 0");
  }
  if (!(t.margin_s >= 0)) throw std::invalid_argument("prioritized: the margin must be >= 0 s");
  for (const TeamMember& m : t.members) {
    Cell target = m.start;
    if (m.target >= 0 && m.target < static_cast<int>(t.targets.size())) {
      target = t.targets[static_cast<size_t>(m.target)];
    }
    PlanRequest r;
    r.grid = t.grid;
    r.start = m.start;
    r.target = target;
    validate_request(r);
  }
}

// Each member as the planner ranks it: its start yaw, its target, its astar path alone, and
// whether it stays (no target, already there, or no path).
std::vector<Robot> team_robots(const TeamPlanRequest& t, const MoveRules& base) {
  std::vector<Robot> robots(t.members.size());
  for (size_t i = 0; i < robots.size(); ++i) {
    Robot& r = robots[i];
    r.m = &t.members[i];
    r.yaw = r.m->start_yaw ? *r.m->start_yaw : maps::dir_to_yaw(r.m->facing);
    r.has_target = r.m->target >= 0 && r.m->target < static_cast<int>(t.targets.size());
    if (r.has_target) r.target = t.targets[static_cast<size_t>(r.m->target)];
    PlanRequest req;
    req.grid = t.grid;
    req.start = r.m->start;
    req.target = r.has_target ? r.target : r.m->start;
    req.start_yaw = r.yaw;
    r.alone = astar_plan(req, base);
    r.stays = !r.has_target || r.target == r.m->start || !r.alone.reachable;
  }
  return robots;
}

}  // namespace

Plan PrioritizedPlanner::plan(const PlanRequest& request) const {
  return AStarPlanner().plan(request);
}

std::vector<Plan> PrioritizedPlanner::plan_team(const TeamPlanRequest& t) const {
  validate_team(t);
  const MoveRules base(t.grid, t.occupancy, {});
  const MotionTiming timing(t.grid.square, t.speed_mps, t.accel_mps2, kTeamSlotSeconds);
  const int margin = timing.slots(t.margin_s);
  const size_t n = t.members.size();
  std::vector<Robot> robots = team_robots(t, base);
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return before(robots[a], robots[b]); });

  std::vector<size_t> promoted;  // planned first, most recently promoted first
  std::set<size_t> fallback;     // follow their astar path
  std::vector<std::vector<TimedAction>> actions(n);
  std::vector<std::string> failure(n);
  for (size_t pass = 0; pass <= 2 * n + 1; ++pass) {
    ReservationTable table(base.cells(), margin);
    MoveRules rules = base;
    for (size_t i : order) {  // robots that do not move: there for ever
      if (!robots[i].stays) continue;
      table.hold(base.index(robots[i].m->start), 0);
      rules.block(robots[i].m->start);
    }
    for (size_t i : order) {  // fallback robots: their astar paths, as a schedule
      if (!fallback.count(i)) continue;
      const auto s =
          schedule(robots[i].alone, robots[i].m->start, robots[i].yaw, timing, t.grid.square);
      reserve(table, base, timing, s, robots[i].target, s.empty() ? 0 : s.back().end);
    }
    std::vector<size_t> seq = promoted;
    for (size_t i : order) {
      if (!robots[i].stays && !fallback.count(i) &&
          std::find(promoted.begin(), promoted.end(), i) == promoted.end()) {
        seq.push_back(i);
      }
    }
    bool restarted = false;
    for (size_t k = 0; k < seq.size() && !restarted; ++k) {
      const Robot& r = robots[seq[k]];
      int alone_slots = 0;
      for (const auto& a : schedule(r.alone, r.m->start, r.yaw, timing, t.grid.square)) {
        alone_slots += a.end - a.begin;
      }
      SpaceTimeQuery q{&rules, &table, &timing, r.m->start, r.target, r.yaw, 0};
      q.horizon = table.last_finite_end() + 3 * alone_slots + 2 * margin + 40;
      // The robots still to plan stand on their start cells and will stay on their targets:
      // go around both when there is a way.
      MoveRules around = rules;
      for (size_t later = k + 1; later < seq.size(); ++later) {
        for (const Cell c : {robots[seq[later]].m->start, robots[seq[later]].target}) {
          if (c != r.m->start && c != r.target) around.block(c);
        }
      }
      q.rules = &around;
      SpaceTimeResult res = space_time_search(q);
      if (!res.found) {  // through them, if there is no way around
        q.rules = &rules;
        res = space_time_search(q);
      }
      if (!res.found) {
        failure[seq[k]] = res.why;
        if (std::find(promoted.begin(), promoted.end(), seq[k]) == promoted.end()) {
          promoted.insert(promoted.begin(), seq[k]);
        } else {
          fallback.insert(seq[k]);
          promoted.erase(std::find(promoted.begin(), promoted.end(), seq[k]));
        }
        restarted = true;
        break;
      }
      actions[seq[k]] = std::move(res.actions);
      reserve(table, base, timing, actions[seq[k]], r.target, res.arrival);
    }
    if (!restarted) break;
    if (pass == 2 * n + 1) {  // cannot happen (each restart promotes or drops one robot)
      for (size_t i : seq) fallback.insert(i);
    }
  }

  std::vector<Plan> out(n);
  for (size_t i = 0; i < n; ++i) {
    const Robot& r = robots[i];
    if (r.stays || fallback.count(i)) {
      out[i] = r.alone;
      if (fallback.count(i)) {
        out[i].why = "prioritized: no plan clear of the team (" + failure[i] +
                     "); following the plain astar path";
      }
      continue;
    }
    out[i] = plan_of(actions[i], r.m->start, r.yaw, timing);
  }
  return out;
}

}  // namespace garcia::plan
