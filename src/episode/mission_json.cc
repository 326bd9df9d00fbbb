#include "episode/mission_json.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace garcia::episode {

using nlohmann::json;

namespace {

constexpr const char* kWhat = "scenario";

[[noreturn]] void bad(const std::string& field, const std::string& message) {
  throw std::invalid_argument(std::string(kWhat) + ": " + field + ": " + message);
}

std::optional<EventKind> parse_kind(const std::string& k) {
  for (EventKind e : {EventKind::kFail, EventKind::kRecover, EventKind::kStall, EventKind::kCancel,
                      EventKind::kLoss}) {
    if (k == to_string(e)) return e;
  }
  return std::nullopt;
}

bool uses_robot(EventKind k) {
  return k == EventKind::kFail || k == EventKind::kRecover || k == EventKind::kStall;
}

EventSpec read_event(const json& j, const std::string& path) {
  ObjectReader r(j, kWhat, path);
  EventSpec e;
  r.get("at_s", &e.at_s, true);
  std::string kind;
  r.get("kind", &kind, true);
  const auto k = parse_kind(kind);
  if (!k)
    r.fail("kind", "'" + kind + "' is not an event; use fail, recover, stall, cancel or loss");
  e.kind = *k;
  // Only the fields of its kind are read: any other is an unknown field.
  if (uses_robot(e.kind)) r.get("robot", &e.robot, true);
  if (e.kind == EventKind::kCancel) r.get("target", &e.target, true);
  if (e.kind == EventKind::kStall || e.kind == EventKind::kLoss) r.get("for_s", &e.for_s, true);
  if (e.kind == EventKind::kLoss) r.get("p", &e.p, true);
  r.reject_unknown();
  return e;
}

void check_time(double v, const std::string& field, bool positive) {
  if (!std::isfinite(v) || v < 0 || (positive && v == 0) || v > 1e6) {
    bad(field, std::string("must be ") + (positive ? "in (0, 1e6]" : "in [0, 1e6]") +
                   " simulated seconds, got " + std::to_string(v));
  }
}

}  // namespace

const char* to_string(Replan r) {
  switch (r) {
    case Replan::kNone:
      return "none";
    case Replan::kOnIdle:
      return "on-idle";
    case Replan::kAutonomous:
      return "autonomous";
    case Replan::kOnChange:
      return "on-change";
  }
  return "none";
}

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::kFail:
      return "fail";
    case EventKind::kRecover:
      return "recover";
    case EventKind::kStall:
      return "stall";
    case EventKind::kCancel:
      return "cancel";
    case EventKind::kLoss:
      return "loss";
  }
  return "fail";
}

std::optional<Replan> parse_replan(const std::string& name) {
  for (Replan r : {Replan::kNone, Replan::kOnIdle, Replan::kAutonomous, Replan::kOnChange}) {
    if (name == to_string(r)) return r;
  }
  return std::nullopt;
}

Cell read_target(const json& j, const std::string& path, TargetTiming* timing) {
  ObjectReader r(j, kWhat, path);
  Cell c;
  r.get("row", &c.row, true);
  r.get("col", &c.col, true);
  r.get("appear_s", &timing->appear_s);
  r.get("service_s", &timing->service_s);
  r.reject_unknown();
  return c;
}

void read_mission(ObjectReader& top, Scenario* s) {
  if (top.has("mission")) {
    ObjectReader m = top.object("mission");
    std::string replan = to_string(s->mission.replan);
    m.get("replan", &replan);
    const auto p = parse_replan(replan);
    if (!p) {
      m.fail("replan",
             "'" + replan + "' is not a policy; use none, on-idle, autonomous or on-change");
    }
    s->mission.replan = *p;
    m.get("serve_radius_m", &s->mission.serve_radius_m);
    m.get("silence_timeout_s", &s->mission.silence_timeout_s);
    m.reject_unknown();
  }
  const auto events = top.array("events");
  for (std::size_t i = 0; i < events.size(); ++i) {
    s->events.push_back(read_event(*events[i], index_path("events", i)));
  }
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

void mission_to_json(const Scenario& s, json* out) {
  json& targets = (*out)["targets"];
  for (std::size_t j = 0; j < s.targets.size() && j < targets.size(); ++j) {
    const TargetTiming t = timing_of(s, j);
    if (t.appear_s != 0) targets[j]["appear_s"] = t.appear_s;
    if (t.service_s != 0) targets[j]["service_s"] = t.service_s;
  }
  const MissionSpec d;
  const MissionSpec& m = s.mission;
  if (m.replan != d.replan || m.serve_radius_m != d.serve_radius_m ||
      m.silence_timeout_s != d.silence_timeout_s) {
    (*out)["mission"] = {{"replan", to_string(m.replan)},
                         {"serve_radius_m", m.serve_radius_m},
                         {"silence_timeout_s", m.silence_timeout_s}};
  }
  if (s.events.empty()) return;
  json events = json::array();
  for (const EventSpec& e : s.events) {
    json j = {{"at_s", e.at_s}, {"kind", to_string(e.kind)}};
    if (uses_robot(e.kind)) j["robot"] = e.robot;
    if (e.kind == EventKind::kCancel) j["target"] = e.target;
    if (e.kind == EventKind::kStall || e.kind == EventKind::kLoss) j["for_s"] = e.for_s;
    if (e.kind == EventKind::kLoss) j["p"] = e.p;
    events.push_back(j);
  }
  (*out)["events"] = events;
}

bool is_mission(const Scenario& s) {
  if (s.mission.replan != Replan::kNone || !s.events.empty()) return true;
  for (const TargetTiming& t : s.timing) {
    if (t.appear_s != 0 || t.service_s != 0) return true;
  }
  return false;
}

}  // namespace garcia::episode
