#include "episode/mission_marks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "episode/json_fields.h"

namespace garcia::episode {

namespace {

// A field that is null/absent (nullopt) or a number; anything else is an error naming it.
std::optional<double> optional_number(const nlohmann::json& j, const char* key,
                                      const std::string& path) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  if (!j[key].is_number()) {
    throw std::invalid_argument("render: result.json " + join_path(path, key) +
                                " must be a number or null, not " + json_kind(j[key]));
  }
  return j[key].get<double>();
}

// The array `key` of object `j` at `path` (must be present).
const nlohmann::json& array_of(const nlohmann::json& j, const char* key, const std::string& path) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_array()) {
    throw std::invalid_argument("render: result.json " + join_path(path, key) +
                                " must be an array");
  }
  return j[key];
}

}  // namespace

void apply_mission_marks(render::PathScene* scene, const Scenario& s, const MissionOut& m) {
  if (s.network.host == HostKind::kExternal && s.mission.replan == Replan::kNone) return;
  if (m.targets.size() != s.targets.size() || scene->targets.size() != s.targets.size()) return;
  for (std::size_t j = 0; j < s.targets.size(); ++j) {
    render::TargetMark& t = scene->targets[j];
    t.appear_s = timing_of(s, j).appear_s;
    t.judged = true;
    t.served_s = m.targets[j].served_s;
    t.served_by = m.targets[j].served_by.value_or(-1);
  }
  for (const EventSpec& e : s.events) {
    const std::size_t j = static_cast<std::size_t>(e.target);
    // A target served before its cancel stays served (the tracker ignores the cancel).
    if (e.kind == EventKind::kCancel && j < scene->targets.size() && !scene->targets[j].served_s &&
        !scene->targets[j].cancelled_s) {
      scene->targets[j].cancelled_s = e.at_s;
    }
    const std::size_t i = static_cast<std::size_t>(e.robot);
    if (i >= scene->robots.size()) continue;
    std::vector<render::Failure>& f = scene->robots[i].failures;
    if (e.kind == EventKind::kFail) {
      const bool first = f.empty();
      const bool known = i < m.robots.size() && m.robots[i].failed_s.has_value();
      f.push_back({first && known ? *m.robots[i].failed_s : e.at_s});
    } else if (e.kind == EventKind::kRecover && !f.empty() &&
               !std::isfinite(f.back().recovered_s)) {
      f.back().recovered_s = std::max(e.at_s, f.back().at_s + 1e-6);
    }
  }
}

std::optional<MissionOut> read_mission_marks(const nlohmann::json& result) {
  if (!result.is_object() || !result.contains("mission")) return std::nullopt;
  const nlohmann::json& mission = result["mission"];
  if (!mission.is_object()) {
    throw std::invalid_argument("render: result.json mission must be an object, not " +
                                json_kind(mission));
  }
  MissionOut out;
  const nlohmann::json& targets = array_of(mission, "targets", "mission");
  for (std::size_t j = 0; j < targets.size(); ++j) {
    const std::string path = index_path("mission.targets", j);
    if (!targets[j].is_object()) {
      throw std::invalid_argument("render: result.json " + path + " must be an object");
    }
    MissionTargetOut t;
    t.index = static_cast<int>(j);
    t.served_s = optional_number(targets[j], "served_s", path);
    const std::optional<double> by = optional_number(targets[j], "served_by", path);
    const bool index = by && *by >= 0 && *by < 1e6 && *by == std::floor(*by);
    if ((t.served_s && !index) || (by && !index)) {
      throw std::invalid_argument(
          "render: result.json " + join_path(path, "served_by") +
          " must be a robot index (a whole number from 0), given with served_s");
    }
    if (by) t.served_by = static_cast<int>(*by);
    out.targets.push_back(t);
  }
  const nlohmann::json& robots = array_of(mission, "robots", "mission");
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string path = index_path("mission.robots", i);
    if (!robots[i].is_object()) {
      throw std::invalid_argument("render: result.json " + path + " must be an object");
    }
    MissionRobotOut r;
    r.index = static_cast<int>(i);
    r.failed_s = optional_number(robots[i], "failed_s", path);
    out.robots.push_back(r);
  }
  return out;
}

}  // namespace garcia::episode
