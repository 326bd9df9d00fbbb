#include "episode/mission_json.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "episode/scenario_fields.h"

namespace garcia::episode {


namespace {

constexpr const char* kWhat = "scenario";

[[noreturn]] void bad(const std::string& field, const std::string& message) {
  throw std::invalid_argument(std::string(kWhat) + ": " + field + ": " + message);
}

void check_time(double v, const std::string& field, bool positive) {
  if (!std::isfinite(v) || v < 0 || (positive && v == 0) || v > 1e6) {
    bad(field, std::string("must be ") + (positive ? "in (0, 1e6]" : "in [0, 1e6]") +
                   " simulated seconds, got " + std::to_string(v));
  }
}

}  // namespace

const char* to_string(Replan r) {
  return enum_name(r);
}

const char* to_string(EventKind k) {
  return enum_name(k);
}

std::optional<Replan> parse_replan(const std::string& name) {
  return enum_from_name<Replan>(name);
}

void check_mission(const Scenario& s) {
  if (!s.timing.empty() && s.timing.size() != s.targets.size()) {
    bad("targets", "timing for " + std::to_string(s.timing.size()) + " of " +
                       std::to_string(s.targets.size()) + " targets");
  }
  for (std::size_t j = 0; j < s.timing.size(); ++j) {
    const std::string path = index_path("targets", j);
    check_time(s.timing[j].appear_s, join_path(path, "appear_s"), false);
    check_time(s.timing[j].service_s, join_path(path, "service_s"), false);
    if (s.timing[j].appear_s > 0 && s.mission.replan == Replan::kNone) {
      bad(join_path(path, "appear_s"),
          "a target appearing after the start needs mission.replan (on-idle, ...); the one-shot "
          "run never sees it");
    }
  }
  const MissionSpec& m = s.mission;
  if (!std::isfinite(m.serve_radius_m) || m.serve_radius_m < 0 || m.serve_radius_m > 10) {
    bad("mission.serve_radius_m",
        "must be in [0, 10] metres (0: reach_radius_m), got " + std::to_string(m.serve_radius_m));
  }
  check_time(m.silence_timeout_s, "mission.silence_timeout_s", true);
  const int robots = static_cast<int>(s.robots.size());
  const int targets = static_cast<int>(s.targets.size());
  std::vector<double> failed_at(static_cast<std::size_t>(robots), -1);  // -1: up
  double last_at = 0;
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const EventSpec& e = s.events[i];
    const std::string path = index_path("events", i);
    check_time(e.at_s, join_path(path, "at_s"), false);
    if (e.at_s < last_at) {
      bad(join_path(path, "at_s"),
          std::to_string(e.at_s) + " is before the event listed ahead of it; list events by at_s");
    }
    last_at = e.at_s;
    if (uses_robot(e.kind) && (e.robot < 0 || e.robot >= robots)) {
      bad(join_path(path, "robot"), std::to_string(e.robot) + " is not a robot index (0.." +
                                        std::to_string(robots - 1) + ")");
    }
    if (e.kind == EventKind::kCancel && (e.target < 0 || e.target >= targets)) {
      bad(join_path(path, "target"), std::to_string(e.target) + " is not a target index (0.." +
                                         std::to_string(targets - 1) + ")");
    }
    if (e.kind == EventKind::kStall || e.kind == EventKind::kLoss) {
      check_time(e.for_s, join_path(path, "for_s"), true);
    }
    if (e.kind == EventKind::kLoss && (!std::isfinite(e.p) || e.p < 0 || e.p >= 1)) {
      bad(join_path(path, "p"),
          "a loss rate is a probability in [0, 1), got " + std::to_string(e.p));
    }
    if (uses_robot(e.kind)) {
      double& f = failed_at[static_cast<std::size_t>(e.robot)];
      if (e.kind == EventKind::kFail) {
        if (f >= 0)
          bad(join_path(path, "kind"), "robot " + std::to_string(e.robot) + " has already failed");
        f = e.at_s;
      } else if (e.kind == EventKind::kRecover) {
        if (f < 0) {
          bad(join_path(path, "kind"),
              "recover of robot " + std::to_string(e.robot) + " with no fail before it");
        }
        f = -1;
      }
    }
  }
}

bool is_mission(const Scenario& s) {
  if (s.mission.replan != Replan::kNone || !s.events.empty()) return true;
  for (const TargetTiming& t : s.timing) {
    if (t.appear_s != 0 || t.service_s != 0) return true;
  }
  return false;
}

}  // namespace garcia::episode
