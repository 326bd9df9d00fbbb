// MotionController: the plan, the steps, the sensor reactions (agents/motion_controller.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "agents/motion_controller.h"
#include "maps/compass.h"
#include "core/log.h"

namespace garcia::agents {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kStallReverseM = 0.05;        // shortest reverse after a STALL
constexpr double kFrontRangerAheadM = 0.105;   // the Garcia's front rangers, ahead of the axle
constexpr double kFrontRangerSideM = 0.045;    // and to either side of the centre line
constexpr double kKnownObstacleSlackM = 0.05;  // a reading this short of a mapped obstacle is it
constexpr double kCentreToleranceM = 0.01;     // this near a cell centre counts as on it
constexpr SimNanos kForever = std::numeric_limits<SimNanos>::max();

bool front_stop(BehaviorStatus s) {
  return s == BehaviorStatus::kFrontLeft || s == BehaviorStatus::kFrontRight;
}
bool fall_stop(BehaviorStatus s) {
  return s == BehaviorStatus::kFallLeft || s == BehaviorStatus::kFallRight;
}
// Compass move index (0 = N ... 7 = NW, net::Dir order) nearest to a yaw.
int compass_of(double yaw) {
  return static_cast<int>(maps::yaw_to_dir(yaw));
}
net::Cell step_cell(net::Cell c, int k) {
  return {c.row + maps::kMoveDRow[static_cast<size_t>(k)], c.col + maps::kMoveDCol[static_cast<size_t>(k)]};
}
std::string cell_text(net::Cell c) {
  return "(" + std::to_string(c.row) + ", " + std::to_string(c.col) + ")";
}
std::string ledge_text(net::Cell c) {
  return "stopped at the table edge in front of cell " + cell_text(c);
}
// Metres driven along the heading `start.yaw` from `start` to `now`.
double along(const Pose2& start, const Pose2& now) {
  return (now.x - start.x) * std::cos(start.yaw) + (now.y - start.y) * std::sin(start.yaw);
}
std::uint64_t queue_step(RobotHardware& body, const plan::MotionStep& s) {
  switch (s.kind) {
    case BehaviorKind::kPivot:
      return body.queue_pivot(s.value);
    case BehaviorKind::kWheels:
      return body.queue_wheels(0, 0, s.value);  // a wait in place
    case BehaviorKind::kMove:
      break;
  }
  return body.queue_move(s.value);
}

// A robot whose odometry puts it further than this from the centre of its cell drives back onto
// the centre before it plans from that cell (plans run between centres, so an offset left by a
// back-up or a stop would stay in every move after it), and once more when its plan ends in
// the target cell off the centre. Under half the 0.10 m reach radius a run is judged by.
constexpr double kRecentreM = 0.04;
constexpr int kMaxCentrings = 3;  // per target: the last drives are not repeated for ever
// A plan that assumes the compass facing of the robot's LOC (thesis-grid, direct) starts with a
// pivot onto that facing when the robot is further off it than this (a STOP mid-pivot).
constexpr double kRealignRad = 5.0 * std::numbers::pi / 180.0;

// The steps that take a robot at odometry pose `o` to the centre `c` (a pivot toward it, or away
// from it for a reverse when it lies behind, and the drive); `yaw` becomes the heading after.
// None when the robot is within kRecentreM.
std::vector<plan::MotionStep> centre_steps(const Pose2& o, maps::Point2 c, double* yaw) {
  *yaw = o.yaw;
  const double dx = c.x - o.x, dy = c.y - o.y;
  const double d = std::hypot(dx, dy);
  if (d <= kRecentreM) return {};
  const double bearing = std::atan2(dy, dx);
  double turn = maps::wrap_angle(bearing - o.yaw);
  double dist = d;
  if (std::abs(turn) > std::numbers::pi / 2) {  // behind: face away and back up
    turn = maps::wrap_angle(turn + std::numbers::pi);
    dist = -d;
  }
  std::vector<plan::MotionStep> out;
  if (std::abs(turn) > 1e-3) out.push_back({BehaviorKind::kPivot, turn});
  out.push_back({BehaviorKind::kMove, dist});
  *yaw = maps::wrap_angle(o.yaw + turn);
  return out;
}

}  // namespace

std::vector<plan::MotionStep> MotionController::onto_own_cell() {
  Round& r = *round_;
  if (planner_->plans_team()) return {};  // team plans are timed from the cells as they are
  const maps::GridSpec grid = map_grid(config_.grid, r.map_rows, r.map_cols);
  if (!grid.contains(r.own.cell)) return {};
  const Pose2 o = body_.odometry();
  double yaw = o.yaw;
  std::vector<plan::MotionStep> out =
      centre_steps(o, grid.cell_center(r.own.cell.row, r.own.cell.col), &yaw);
  if (planner_->uses_map()) {
    m_.start_yaw = yaw;  // map-aware plans start from the real heading, after the drive
  } else {
    const double turn = maps::wrap_angle(maps::dir_to_yaw(r.own.dir) - yaw);
    if (std::abs(turn) > kRealignRad || (!out.empty() && std::abs(turn) > 1e-3)) {
      out.push_back({BehaviorKind::kPivot, turn});
    }
  }
  if (!out.empty()) {
    GARCIA_LOG(kInfo, "agent") << config_.address << ": off the centre of " << cell_text(r.own.cell)
                               << " or its facing: " << out.size() << " behaviours back first";
  }
  return out;
}

plan::Plan MotionController::plan_own(int target) {
  Round& r = *round_;
  const maps::GridSpec grid = map_grid(config_.grid, r.map_rows, r.map_cols);
  if (planner_->plans_team()) {
    // Every robot of the decision, from where the round found it, to the target the decision
    // gave it (-1: none known, it stays put). No real headings: the others do not know ours,
    // and every robot must compute the same plans from the same decision.
    plan::TeamPlanRequest t;
    t.grid = grid;
    t.occupancy = config_.occupancy.get();
    t.targets = r.targets;
    t.speed_mps = body_.speed();
    size_t self = 0;
    for (size_t i = 0; i < r.rec.robots.size(); ++i) {
      const std::string& a = r.rec.robots[i];
      plan::TeamMember m;
      m.address = a;
      m.target = i < r.rec.assignment.size() ? r.rec.assignment[i] : -1;
      if (a == config_.address) {
        m.start = r.own.cell;
        m.facing = r.own.dir;
        m.target = target;
        self = t.members.size();
      } else {
        const auto it = peers_->find(a);
        if (it == peers_->end() || !it->second.loc || !grid.contains(it->second.loc->cell)) continue;
        m.start = it->second.loc->cell;
        m.facing = it->second.loc->dir;
      }
      t.members.push_back(m);
    }
    std::vector<plan::Plan> plans = planner_->plan_team(t);
    return plans.at(self);
  }
  plan::PlanRequest req;
  req.grid = grid;
  req.start = r.own.cell;
  req.facing = r.own.dir;
  req.target = m_.waypoint ? *m_.waypoint : r.targets.at(static_cast<size_t>(target));
  if (planner_->uses_map()) {
    req.start_yaw = m_.start_yaw ? *m_.start_yaw : body_.odometry().yaw;
    req.occupancy = config_.occupancy.get();
  }
  return planner_->plan(req);
}

MotionController::MotionController(const AgentConfig& config, RobotHardware& body,
                                   const plan::Planner& planner, Rng& reaction_rng)
    : config_(config), body_(body), planner_(&planner), reaction_rng_(reaction_rng) {}

void MotionController::reset() {
  m_ = MotionState{};
  ids_.clear();
}

void MotionController::finish() {
  if (m_.stepwise) {  // leave the rangers off (a STOP may have cut a move short)
    body_.set_ranger_threshold(Ranger::kFrontLeft, 0);
    body_.set_ranger_threshold(Ranger::kFrontRight, 0);
  }
}

void MotionController::start(Round& round, const std::map<std::string, Peer>& peers, int target,
                             SimNanos now) {
  round_ = &round;
  peers_ = &peers;
  Round& r = round;
  r.target = target;
  r.rec.drive_start_s = to_seconds(now);
  MotionState& m = m_;
  m.stepwise = planner_->uses_map() || planner_->plans_team();
  if (m.stepwise && !planner_->plans_team()) choose_parking(target, now);
  const std::vector<plan::MotionStep> back = onto_own_cell();
  plan::Plan plan = plan_own(target);
  m.start_yaw.reset();
  plan.steps.insert(plan.steps.begin(), back.begin(), back.end());
  GARCIA_LOG(kInfo, "agent") << config_.address << ": going to t" << target << " ("
                             << plan.steps.size() << " behaviours"
                             << (m.stepwise ? ", step by step" : "") << ")";
  if (!m.stepwise) {  // open loop: the whole plan at once, rangers as they are (off)
    for (const plan::MotionStep& s : plan.steps) ids_.push_back(queue_step(body_, s));
    return;
  }
  if (!plan.reachable) {
    m.outcome = "unreachable";
    m.detail = plan.why;
    return;  // idle: update() says it is over at the next tick
  }
  for (const plan::MotionStep& s : plan.steps) m.queue.push_back({s, true});
  if (!m.queue.empty()) run_step(now);
}

bool MotionController::update(Round& round, const std::map<std::string, Peer>& peers,
                              bool moving, SimNanos now) {
  round_ = &round;
  peers_ = &peers;
  Round& r = round;
  for (BehaviorResult& b : body_.take_results()) {
    auto it = std::find(ids_.begin(), ids_.end(), b.id);
    if (it != ids_.end()) ids_.erase(it);
    r.rec.behaviours.push_back(b);
  }
  if (m_.stepwise && moving) {
    arm_rangers();
    if (!step_on(now)) return false;
  }
  return body_.idle() && ids_.empty();
}

bool MotionController::step_on(SimNanos now) {
  Round& r = *round_;
  MotionState& m = m_;
  if (!body_.idle() || !ids_.empty()) return false;  // the step is still running
  if (m.running) {
    const bool plan_step = m.running->plan;
    m.running.reset();
    const BehaviorResult& b = r.rec.behaviours.back();  // one step at a time: its result
    if (b.status != BehaviorStatus::kNormal) {
      if (plan_step) {
        react(b, now);
      } else {  // a backoff or side step that did not end NORMAL: go on with the reaction
        GARCIA_LOG(kDebug, "agent")
            << config_.address << ": reaction step ended " << to_string(b.status);
      }
    }
  }
  if (m.outcome.empty() && m.queue.empty() && m.replan_after) {
    m.replan_after = false;
    replan(now);
  }
  if (m.outcome.empty() && m.queue.empty() && !m.replan_after && m.waypoint && hold_step(now)) {
    run_step(now);  // one more wait at the waiting cell
    return false;
  }
  if (m.outcome.empty() && m.queue.empty() && !m.replan_after && m.centrings < kMaxCentrings) {
    // The plan is done. In the target cell but off its centre (drift, a back-up): drive onto it.
    const Pose2 o = body_.odometry();
    const maps::GridSpec grid = map_grid(config_.grid, r.map_rows, r.map_cols);
    const net::Cell goal = r.targets.at(static_cast<size_t>(r.target));
    double yaw = 0;
    if (grid.cell_of(o.x, o.y) == goal) {
      for (const plan::MotionStep& s : centre_steps(o, grid.cell_center(goal.row, goal.col), &yaw)) {
        m.queue.push_back({s, true});
      }
      if (!m.queue.empty()) ++m.centrings;
    }
  }
  if (m.outcome.empty() && !m.queue.empty()) {
    run_step(now);
    return false;
  }
  arm_rangers();  // nothing running: rangers off
  return true;
}

void MotionController::run_step(SimNanos now) {
  MotionState& m = m_;
  m.running = m.queue.front();
  m.queue.pop_front();
  m.step_start = body_.odometry();
  arm_rangers();  // before the behaviour starts
  ids_.push_back(queue_step(body_, m.running->step));
  (void)now;
}

void MotionController::arm_rangers() {
  // Armed only while driving forward, and only for what lies before the move's end (plus the
  // clearance): a wall beyond the end cell must not end a move that stops short of it anyway.
  // Pivots, waits and reverses run with the front rangers off (a pivot beside a wall must not
  // end by them).
  const MotionState& m = m_;
  double t = 0;
  if (m.running && m.running->step.kind == BehaviorKind::kMove && m.running->step.value > 0 &&
      !m.running->rangers_off && config_.reaction.front_threshold_m > 0) {
    const double remaining =
        std::max(0.0, m.running->step.value - along(m.step_start, body_.odometry()));
    t = std::min(config_.reaction.front_threshold_m, remaining + kRangerArmClearanceM);
  }
  body_.set_ranger_threshold(Ranger::kFrontLeft, t);
  body_.set_ranger_threshold(Ranger::kFrontRight, t);
}

bool MotionController::count_replan(SimNanos now) {
  MotionState& m = m_;
  if (m.replans < config_.reaction.max_replans) {
    round_->rec.replans = ++m.replans;
    return true;
  }
  m.queue.clear();
  m.replan_after = false;
  if (m.ledge) {
    m.outcome = "ledge";
    m.detail = ledge_text(*m.ledge);
  } else {
    m.outcome = "gave-up";
    m.detail = "gave up after " + std::to_string(m.replans) + " replans: last blocked cell " +
               cell_text(m.last_blocked) + " (" + to_string(m.last_status) + ")";
  }
  (void)now;
  return false;
}

bool MotionController::saw_known_obstacle(BehaviorStatus status, const Pose2& o,
                                   const maps::GridSpec& grid) const {
  const maps::OccupancyMap* occ = config_.occupancy.get();
  if (occ == nullptr || occ->empty()) return false;
  const bool left = status == BehaviorStatus::kFrontLeft;
  const double reading =
      body_.rangers()[static_cast<size_t>(left ? Ranger::kFrontLeft : Ranger::kFrontRight)];
  if (!(reading > 0)) return false;
  // The sensor sits kFrontRangerAheadM ahead of the axle and kFrontRangerSideM to its side,
  // its ray 30 degrees outward; the object is `reading` along the ray.
  const double side = left ? 1.0 : -1.0;
  const double c = std::cos(o.yaw), s = std::sin(o.yaw);
  const double sx = o.x + kFrontRangerAheadM * c - side * kFrontRangerSideM * s;
  const double sy = o.y + kFrontRangerAheadM * s + side * kFrontRangerSideM * c;
  const double ray = o.yaw + side * kPi / 6;
  // The reading is noisy and the map's cells are coarse: the point a little beyond counts too
  // (a wall's face is a cell edge, so a reading a few centimetres short lands in a free cell).
  for (double d : {reading, reading + kKnownObstacleSlackM}) {
    const net::Cell hit = grid.cell_of(sx + d * std::cos(ray), sy + d * std::sin(ray));
    if (!grid.contains(hit) || occ->blocked(hit)) return true;
  }
  return false;
}

MotionController::StopSite MotionController::stop_site(const BehaviorResult& b,
                                                        const maps::GridSpec& grid) const {
  const Pose2 o = body_.odometry();
  const int k = compass_of(o.yaw);
  StopSite site;
  // Back to the last cell centre the move passed (plans run between centres, so a replan
  // starts from one); `here` is that cell.
  site.here = grid.cell_of(o.x, o.y);
  if (b.kind == BehaviorKind::kMove && b.param > 0) {
    const double pitch = grid.square * (k % 2 != 0 ? std::numbers::sqrt2 : 1.0);
    const double d = std::max(0.0, along(m_.step_start, o));
    const double n = std::floor((d + kCentreToleranceM) / pitch);
    site.reverse = std::max(0.0, d - n * pitch);
    site.here = grid.cell_of(m_.step_start.x + n * pitch * std::cos(m_.step_start.yaw),
                             m_.step_start.y + n * pitch * std::sin(m_.step_start.yaw));
    if (b.status == BehaviorStatus::kStall || fall_stop(b.status)) {
      site.reverse = std::max(site.reverse, kStallReverseM);  // off what it pushes / the edge
    }
  }
  // The cell of what stopped it: a front ranger's reading puts the object on the heading
  // (rangers 0.105 m ahead of the axle, angled 30 degrees out); a stall, at the bumper.
  const auto rg = body_.rangers();
  double seen_m = 0;
  for (int i = 0; i < 2; ++i) {
    if (rg[static_cast<size_t>(i)] > 0 && (seen_m == 0 || rg[static_cast<size_t>(i)] < seen_m)) {
      seen_m = rg[static_cast<size_t>(i)];
    }
  }
  const double reach = front_stop(b.status) && seen_m > 0
                           ? kFrontRangerAheadM + seen_m * std::cos(kPi / 6) + 0.02
                           : kFrontRangerAheadM + 0.05;
  site.seen = grid.cell_of(o.x + reach * std::cos(o.yaw), o.y + reach * std::sin(o.yaw));
  return site;
}

void MotionController::react(const BehaviorResult& b, SimNanos now) {
  Round& r = *round_;
  MotionState& m = m_;
  const MotionReaction& cfg = config_.reaction;
  const maps::GridSpec grid = map_grid(config_.grid, r.map_rows, r.map_cols);
  const Pose2 o = body_.odometry();
  const int k = compass_of(o.yaw);
  const bool forward = b.kind == BehaviorKind::kMove && b.param > 0;
  const StopSite site = stop_site(b, grid);
  const double reverse = site.reverse;
  const net::Cell here = site.here, seen = site.seen;
  // A front ranger that saw a known obstacle (its ray meets a wall or a box of the map at a
  // shallow angle, e.g. on a diagonal beside a wall) found nothing new: the plan already keeps
  // the chassis clear of it by the map's margin, so the move goes on, its rangers off.
  const maps::OccupancyMap* occ = config_.occupancy.get();
  if (forward && front_stop(b.status) && saw_known_obstacle(b.status, o, grid)) {
    const double left = b.param - std::max(0.0, along(m.step_start, o));
    GARCIA_LOG(kDebug, "agent") << config_.address << ": " << to_string(b.status)
                                << " sees a mapped obstacle; the move goes on (" << left << " m)";
    if (left > 1e-3) m.queue.push_front({{BehaviorKind::kMove, left}, true, true});
    return;
  }
  net::Cell ahead = step_cell(here, k);
  if (forward && grid.contains(seen) && !(seen == here) && !(seen == grid.cell_of(o.x, o.y))) {
    ahead = seen;
  }
  m.last_blocked = ahead;
  m.last_status = b.status;
  if (fall_stop(b.status)) m.ledge = ahead;
  GARCIA_LOG(kInfo, "agent") << config_.address << ": " << to_string(b.status) << " at "
                             << to_seconds(now) << " s in front of cell " << cell_text(ahead);
  m.queue.clear();  // the rest of the old plan: replaced by the reaction and a new plan
  if (!count_replan(now)) return;
  auto push = [&](BehaviorKind kind, double value) {
    if (value != 0) m.queue.push_back({{kind, value}, false});
  };
  auto mark = [&](SimNanos until, bool ledge) {
    if (!grid.contains(ahead)) return;
    std::erase_if(m.avoided, [&](const AvoidedCell& a) { return a.cell == ahead; });
    m.avoided.push_back({ahead, until, ledge});
  };
  m.replan_after = true;
  if (reverse > kCentreToleranceM / 2) push(BehaviorKind::kMove, -reverse);
  if (fall_stop(b.status)) {  // beyond the edge for the rest of the round
    mark(kForever, true);
    return;
  }
  const double backoff = reaction_rng_.uniform(cfg.backoff_min_s, cfg.backoff_max_s);
  const SimNanos blocked_until = now + from_seconds(cfg.blocked_for_s);
  if (forward && (front_stop(b.status) || b.status == BehaviorStatus::kStall) &&
      !(m.passed_once == ahead)) {
    // Head-on rule: of two robots driving at each other, the one heading N, NE, E or SE
    // yields (steps aside to a free neighbour cell and waits), the other waits for it to clear
    // and goes on without marking the cell. Opposite headings always split this way.
    if (k >= 0 && k <= 3) {
      for (int turn : {2, -2, 3, -3, 4}) {
        const int s = (k + turn + maps::kCompassMoves) % maps::kCompassMoves;
        const net::Cell c = step_cell(here, s);
        const bool avoided = std::any_of(m.avoided.begin(), m.avoided.end(),
                                         [&](const AvoidedCell& a) { return a.cell == c; });
        if (!grid.contains(c) || avoided ||
            (occ && (occ->blocked(c) || occ->move_blocked(here, s))))
          continue;
        push(BehaviorKind::kPivot, maps::wrap_angle(maps::dir_to_yaw(static_cast<net::Dir>(s)) - o.yaw));
        push(BehaviorKind::kMove, grid.square * (s % 2 != 0 ? std::numbers::sqrt2 : 1.0));
        break;
      }
      mark(blocked_until, false);
      push(BehaviorKind::kWheels, backoff);
    } else {
      // Long enough for the yielder to back up, turn a quarter and drive one cell.
      const double yield_s =
          (2 * grid.square + plan::kPivotMetresPerRadian * kPi) / std::max(body_.speed(), 0.05);
      m.passed_once = ahead;
      push(BehaviorKind::kWheels, backoff + yield_s);
    }
    return;
  }
  if (forward) mark(blocked_until, false);
  push(BehaviorKind::kWheels, backoff);
}

void MotionController::replan(SimNanos now) {
  Round& r = *round_;
  MotionState& m = m_;
  std::erase_if(m.avoided, [&](const AvoidedCell& a) { return !a.ledge && a.until <= now; });
  const maps::GridSpec grid = map_grid(config_.grid, r.map_rows, r.map_cols);
  const net::Cell goal = m.waypoint ? *m.waypoint : r.targets.at(static_cast<size_t>(r.target));
  const Pose2 o = body_.odometry();
  const net::Cell here = grid.cell_of(o.x, o.y);
  if (!grid.contains(here)) {
    m.outcome = "gave-up";
    m.detail = "odometry puts the robot off the map";
    return;
  }
  const bool goal_beyond_edge =
      std::any_of(m.avoided.begin(), m.avoided.end(),
                  [&](const AvoidedCell& a) { return a.ledge && a.cell == goal; });
  if (goal_beyond_edge) {
    m.outcome = "ledge";
    m.detail = ledge_text(goal);
    return;
  }
  // From the centre of the cell it is in: drive there first if a stop left it off the centre.
  double yaw = o.yaw;
  const std::vector<plan::MotionStep> centring =
      centre_steps(o, grid.cell_center(here.row, here.col), &yaw);
  plan::PlanRequest req;
  req.grid = grid;
  req.start = here;
  req.facing = maps::yaw_to_dir(yaw);
  req.target = goal;
  req.start_yaw = yaw;
  req.occupancy = config_.occupancy.get();
  for (const AvoidedCell& a : m.avoided) {
    if (!(a.cell == here)) req.avoid.push_back(a.cell);
  }
  const plan::Plan p = planner_->plan(req);
  if (p.reachable) {
    for (const plan::MotionStep& s : centring) m.queue.push_back({s, true});
    for (const plan::MotionStep& s : p.steps) m.queue.push_back({s, true});
    GARCIA_LOG(kInfo, "agent") << config_.address << ": replan " << m.replans << " from "
                               << cell_text(here) << ": " << p.steps.size() << " behaviours";
    return;
  }
  // No way around what it avoids: forget the oldest cell seen blocked, wait, try again.
  const auto oldest = std::find_if(m.avoided.begin(), m.avoided.end(),
                                   [](const AvoidedCell& a) { return !a.ledge; });
  if (oldest == m.avoided.end()) {
    m.outcome = m.ledge ? "ledge" : "unreachable";
    m.detail = m.ledge ? ledge_text(*m.ledge) : p.why;
    return;
  }
  if (!count_replan(now)) return;
  m.avoided.erase(oldest);
  m.queue.push_back({{BehaviorKind::kWheels, reaction_rng_.uniform(config_.reaction.backoff_min_s,
                                                                   config_.reaction.backoff_max_s)},
                     false});
  m.replan_after = true;
}

}  // namespace garcia::agents
