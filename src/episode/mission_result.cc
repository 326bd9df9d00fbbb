#include "episode/mission_result.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace garcia::episode {

namespace {

// Ground-truth distance robot `robot` drove between `from_s` and `to_s` (sample to sample).
double driven(const std::vector<TrajectorySample>& samples, int robot, double from_s, double to_s) {
  double d = 0;
  const TrajectorySample* prev = nullptr;
  for (const TrajectorySample& t : samples) {
    if (t.robot != robot || t.t < from_s) continue;
    if (t.t > to_s) break;
    if (prev != nullptr) d += std::hypot(t.x - prev->x, t.y - prev->y);
    prev = &t;
  }
  return d;
}

// The round (index into `starts`) a decision that began at `begin_s` belongs to.
int round_of(const std::vector<double>& starts, double begin_s) {
  int k = -1;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    if (starts[i] <= begin_s + 1e-9) k = static_cast<int>(i);
  }
  return k;
}

}  // namespace

int scenario_target(const Scenario& s, const agents::DecisionRecord& d) {
  if (d.own_target < 0 || static_cast<std::size_t>(d.own_target) >= d.targets.size()) return -1;
  const Cell c = d.targets[static_cast<std::size_t>(d.own_target)];
  const auto it = std::find(s.targets.begin(), s.targets.end(), c);
  return it == s.targets.end() ? -1 : static_cast<int>(it - s.targets.begin());
}

std::vector<double> round_starts(const std::vector<agents::AgentResult>& agents) {
  std::vector<double> begins;
  for (const agents::AgentResult& a : agents) {
    for (const agents::DecisionRecord& d : a.decisions) {
      if (d.begin_s >= 0) begins.push_back(d.begin_s);
    }
  }
  std::sort(begins.begin(), begins.end());
  std::vector<double> starts;
  for (double b : begins) {
    if (starts.empty() || b > starts.back() + kRoundGapS) starts.push_back(b);
  }
  return starts;
}

MissionOut mission_out(const MissionInputs& in) {
  const Scenario& s = *in.scenario;
  MissionOut out;
  const std::vector<double> starts = round_starts(in.agents);
  out.rounds = static_cast<int>(starts.size());
  out.interruptions = in.interruptions;
  const std::size_t m = s.targets.size();
  std::vector<std::set<int>> rounds_of(m);  // rounds that gave target j to a robot
  for (std::size_t j = 0; j < m; ++j) {
    MissionTargetOut t;
    t.index = static_cast<int>(j);
    t.appear_s = timing_of(s, j).appear_s;
    if (j < in.targets.size() && in.targets[j].served_s) {
      t.served_s = in.targets[j].served_s;
      t.served_by = in.targets[j].served_by;
    }
    out.targets.push_back(t);
  }
  for (std::size_t i = 0; i < in.agents.size(); ++i) {
    MissionRobotOut r;
    r.index = static_cast<int>(i);
    r.distance_m = i < in.path_length_m.size() ? in.path_length_m[i] : 0;
    if (i < in.failed_s.size()) r.failed_s = in.failed_s[i];
    double driving = 0;
    for (const agents::DecisionRecord& d : in.agents[i].decisions) {
      const int j = scenario_target(s, d);
      if (j < 0 || d.decided_s < 0) continue;
      if (d.leg > 0 && d.drive_start_s < 0) continue;  // a route's later task, never driven
      r.tasks.push_back(j);
      for (const BehaviorResult& b : d.behaviours) {
        if (b.started >= 0 && b.status != BehaviorStatus::kNormal) {
          r.stops.push_back({j, to_string(b.status), to_seconds(b.ended)});
        }
      }
      MissionTargetOut& t = out.targets[static_cast<std::size_t>(j)];
      if (!t.first_assigned_s || d.decided_s < *t.first_assigned_s)
        t.first_assigned_s = d.decided_s;
      rounds_of[static_cast<std::size_t>(j)].insert(round_of(starts, d.begin_s));
      // A drive ends with its motion, or when the robot failed on it, or with the run.
      // A route's later task is driven from the end of the previous one's service.
      const double start = d.leg > 0 ? d.drive_start_s : d.decided_s;
      double end = d.motion_end_s >= 0 ? d.motion_end_s : in.end_s;
      if (d.motion_end_s < 0 && r.failed_s && *r.failed_s >= start) end = *r.failed_s;
      driving += std::max(0.0, end - start);
      // This drive served the target when its service began at this motion's end.
      const bool served =
          t.served_by && *t.served_by == static_cast<int>(i) && d.motion_end_s >= 0 &&
          std::abs(*t.served_s -
                   (d.motion_end_s + timing_of(s, static_cast<std::size_t>(j)).service_s)) < 1e-6;
      if (!served && in.trajectory != nullptr) {
        r.wasted_m += driven(*in.trajectory, static_cast<int>(i), start, end);
      }
    }
    const double failed_for = i < in.failed_for_s.size() ? in.failed_for_s[i] : 0;
    r.idle_s = std::max(0.0, in.end_s - driving - failed_for);
    out.robots.push_back(std::move(r));
  }
  double latency_sum = 0, wait_sum = 0;
  int served = 0, assigned = 0;
  for (std::size_t j = 0; j < m; ++j) {
    MissionTargetOut& t = out.targets[j];
    t.reassigned = std::max(0, static_cast<int>(rounds_of[j].size()) - 1);
    if (t.first_assigned_s) {
      wait_sum += *t.first_assigned_s - t.appear_s;
      ++assigned;
    }
    if (!t.served_s) continue;
    const double latency = *t.served_s - t.appear_s;
    latency_sum += latency;
    ++served;
    out.latency_max_s = std::max(out.latency_max_s.value_or(latency), latency);
    out.makespan_s = std::max(out.makespan_s.value_or(*t.served_s), *t.served_s);
  }
  if (served > 0) {
    out.latency_mean_s = latency_sum / served;
    out.messages_per_served = static_cast<double>(in.messages) / served;
  }
  if (assigned > 0) out.wait_mean_s = wait_sum / assigned;
  return out;
}

}  // namespace garcia::episode
