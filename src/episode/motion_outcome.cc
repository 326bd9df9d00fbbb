#include "episode/motion_outcome.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace garcia::episode {

namespace {

// The last behaviour that ran (started), or nullptr.
const BehaviourOut* last_run(const std::vector<BehaviourOut>& bs) {
  for (auto it = bs.rbegin(); it != bs.rend(); ++it) {
    if (it->started_s >= 0) return &*it;
  }
  return nullptr;
}

// Per robot, the smallest distance to any other robot over the samples taken at one time.
std::vector<double> min_distances(const std::vector<TrajectorySample>& samples, std::size_t n) {
  std::vector<double> best(n, INFINITY);
  std::size_t i = 0;
  while (i < samples.size()) {
    std::size_t end = i;
    while (end < samples.size() && samples[end].t == samples[i].t) ++end;  // one sample time
    for (std::size_t a = i; a < end; ++a) {
      for (std::size_t b = a + 1; b < end; ++b) {
        const auto ra = static_cast<std::size_t>(samples[a].robot);
        const auto rb = static_cast<std::size_t>(samples[b].robot);
        if (ra >= n || rb >= n || ra == rb) continue;
        const double d = std::hypot(samples[a].x - samples[b].x, samples[a].y - samples[b].y);
        best[ra] = std::min(best[ra], d);
        best[rb] = std::min(best[rb], d);
      }
    }
    i = end;
  }
  return best;
}

std::string fmt(const char* f, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The last contact of robot `ro` that began at or before `until_s`, or nullptr.
const CollisionOut* last_contact(const EpisodeResult& res, const RobotOut& ro, double until_s) {
  const std::string me = "r" + std::to_string(ro.index);
  const CollisionOut* last = nullptr;
  for (const CollisionOut& c : res.collisions) {
    if (c.time_s <= until_s + 1e-9 && (c.a == me || c.b == me)) last = &c;
  }
  return last;
}

// The robot or geom in contact `c` that is not robot `ro`.
std::string other_of(const CollisionOut& c, const RobotOut& ro) {
  return c.a == "r" + std::to_string(ro.index) ? c.b : c.a;
}

// Why `ro` is not at its target, e.g. "STALL at 12.3 s, blocked by r0" or "fell at 3.1 s".
std::string why(const EpisodeResult& res, const RobotOut& ro) {
  const std::string me = "r" + std::to_string(ro.index);
  for (const FallOut& f : res.falls) {
    if (f.robot == me) return "fell at " + fmt("%.1f", f.time_s) + " s";
  }
  // The robot ended the attempt itself after reacting to its sensors (docs/motion.md).
  if (ro.decision_outcome == "gave-up" || ro.decision_outcome == "ledge" ||
      ro.decision_outcome == "unreachable") {
    std::string out = ro.decision_outcome + ": " + ro.decision_detail;
    if (const CollisionOut* c = last_contact(res, ro, INFINITY)) {
      out += "; last contact with " + other_of(*c, ro) + " at " + fmt("%.1f", c->time_s) + " s";
    }
    return out;
  }
  const BehaviourOut* b = last_run(ro.behaviours);
  if (b == nullptr) {
    return ro.behaviours.empty() ? "it ran no behaviour" : "none of its behaviours ran";
  }
  if (b->status != "NORMAL") {
    std::string out = b->status + " in a " + b->kind + " at " + fmt("%.1f", b->ended_s) + " s";
    if (const CollisionOut* c = last_contact(res, ro, b->ended_s)) {
      out += ", blocked by " + other_of(*c, ro);
    }
    return out;
  }
  // It drove its whole plan: short of the target by drift, or pushed there by a contact.
  std::string out = "every behaviour ended NORMAL";
  if (const CollisionOut* c = last_contact(res, ro, INFINITY)) {
    out += "; last contact with " + other_of(*c, ro) + " at " + fmt("%.1f", c->time_s) + " s";
  }
  return out;
}

}  // namespace

void fill_motion_outcomes(EpisodeResult* res, const std::vector<TrajectorySample>& trajectory) {
  const std::vector<double> closest = min_distances(trajectory, res->robots.size());
  res->reached = 0;
  res->with_target = 0;
  for (RobotOut& ro : res->robots) {
    if (const BehaviourOut* b = last_run(ro.behaviours)) ro.stopped_by = b->status;
    const double d = closest[static_cast<std::size_t>(ro.index)];
    if (std::isfinite(d)) ro.min_robot_distance_m = d;
    if (!ro.target) {
      ro.reached.reset();
      continue;
    }
    ++res->with_target;
    ro.reached =
        ro.distance_to_target_m && *ro.distance_to_target_m <= res->scenario.reach_radius_m;
    if (*ro.reached) {
      ++res->reached;
    } else {
      ro.arrival_s.reset();
    }
  }
}

std::string describe_not_reached(const EpisodeResult& res) {
  std::string out;
  for (const RobotOut& ro : res.robots) {
    if (!ro.target || ro.reached.value_or(false)) continue;
    std::string line = "robot " + std::to_string(ro.index) + " (" + ro.address + "): target " +
                       std::to_string(*ro.target);
    if (ro.target_cell) {
      line += " at (" + std::to_string(ro.target_cell->row) + ", " +
              std::to_string(ro.target_cell->col) + ")";
    }
    line += " not reached";
    if (ro.distance_to_target_m) {
      line += ", " + fmt("%.2f", *ro.distance_to_target_m) + " m from its centre";
    }
    line += ": " + why(res, ro);
    out += (out.empty() ? "" : "; ") + line;
  }
  return out;
}

}  // namespace garcia::episode
