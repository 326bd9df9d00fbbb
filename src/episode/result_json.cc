#include "episode/result_json.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "episode/radio_result.h"
#include "episode/records_json.h"
#include "episode/scenario_json.h"

namespace garcia::episode {

using nlohmann::json;

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kTimeLimit:
      return "time_limit";
    case Outcome::kNoAgreement:
      return "no_agreement";
    case Outcome::kFailed:
      return "failed";
    case Outcome::kNoDecision:
      return "no_decision";
    case Outcome::kNotReached:
      return "not_reached";
  }
  return "failed";
}

int exit_code(Outcome o) {
  switch (o) {
    case Outcome::kCompleted:
      return 0;
    case Outcome::kTimeLimit:
      return 3;
    case Outcome::kNoAgreement:
      return 4;
    case Outcome::kFailed:
      return 5;
    case Outcome::kNoDecision:
      return 6;
    case Outcome::kNotReached:
      return 7;
  }
  return 5;
}

namespace {

template <typename T>
json opt(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
}

json opt_cell(const std::optional<Cell>& c) {
  return c ? to_json(*c) : json(nullptr);
}

json pose(const PoseOut& p) {
  return json{{"x", p.x}, {"y", p.y}, {"yaw", p.yaw}};
}

json assignment_array(const std::vector<std::optional<int>>& a) {
  json out = json::array();
  for (const auto& t : a) out.push_back(opt(t));
  return out;
}

json mission_json(const MissionOut& m) {
  json targets = json::array();
  for (const MissionTargetOut& t : m.targets) {
    targets.push_back({{"index", t.index},
                       {"appear_s", t.appear_s},
                       {"first_assigned_s", opt(t.first_assigned_s)},
                       {"reassigned", t.reassigned},
                       {"served_s", opt(t.served_s)},
                       {"served_by", opt(t.served_by)}});
  }
  json robots = json::array();
  for (const MissionRobotOut& r : m.robots) {
    json ro{{"index", r.index},       {"tasks", r.tasks},   {"distance_m", r.distance_m},
            {"wasted_m", r.wasted_m}, {"idle_s", r.idle_s}, {"failed_s", opt(r.failed_s)}};
    // Only when a behaviour stopped, so results without one keep their fields.
    for (const MissionStopOut& st : r.stops) {
      ro["stops"].push_back({{"task", st.task}, {"status", st.status}, {"ended_s", st.ended_s}});
    }
    robots.push_back(std::move(ro));
  }
  json out{{"targets", targets},
           {"robots", robots},
           {"makespan_s", opt(m.makespan_s)},
           {"latency_mean_s", opt(m.latency_mean_s)},
           {"latency_max_s", opt(m.latency_max_s)},
           {"wait_mean_s", opt(m.wait_mean_s)},
           {"rounds", m.rounds},
           {"interruptions", m.interruptions},
           {"messages_per_served", opt(m.messages_per_served)}};
  if (m.optimum) {
    const auto gap = [](const RouteGapOut& g) {
      return json{
          {"cost", g.cost}, {"optimum", g.optimum}, {"gap", g.gap}, {"gap_ratio", g.gap_ratio}};
    };
    out["optimum"] = json{{"sum", gap(m.optimum->sum)}, {"makespan", gap(m.optimum->makespan)}};
  }
  return out;
}

}  // namespace

json to_json(const EpisodeResult& r) {
  json assignment = json::array();
  json robots = json::array();
  for (const RobotOut& ro : r.robots) {
    assignment.push_back(
        {{"robot", ro.index}, {"address", ro.address}, {"target", opt(ro.target)}});
    json behaviours = json::array();
    for (const BehaviourOut& b : ro.behaviours) behaviours.push_back(to_json(b));
    robots.push_back({{"index", ro.index},
                      {"address", ro.address},
                      {"start", to_json(ro.start)},
                      {"facing", ro.facing},
                      {"target", opt(ro.target)},
                      {"target_cell", opt_cell(ro.target_cell)},
                      {"view", assignment_array(ro.view)},
                      {"final_pose", pose(ro.final_pose)},
                      {"final_odometry", pose(ro.final_odometry)},
                      {"distance_to_target_m", opt(ro.distance_to_target_m)},
                      {"path_length_m", ro.path_length_m},
                      {"arrival_s", opt(ro.arrival_s)},
                      {"reached", opt(ro.reached)},
                      {"stopped_by", opt(ro.stopped_by)},
                      {"min_robot_distance_m", opt(ro.min_robot_distance_m)},
                      {"stops", ro.stops},
                      {"replans", ro.replans},
                      {"behaviours", behaviours},
                      {"decision_outcome", ro.decision_outcome},
                      {"decision_detail", ro.decision_detail},
                      {"pulled_in", ro.pulled_in}});
  }
  json collisions = json::array();
  for (const CollisionOut& c : r.collisions) collisions.push_back(to_json(c));
  json falls = json::array();
  for (const FallOut& f : r.falls) falls.push_back(to_json(f));
  json out{
      {"format", "garcia-arena result 1"},
      {"scenario", to_json(r.scenario)},
      {"outcome", to_string(r.outcome)},
      {"reason", r.reason},
      {"assignment", assignment},
      {"agreement", r.decided ? json(r.agreement) : json(nullptr)},
      {"valid", r.decided ? json(r.valid) : json(nullptr)},
      {"reached", {{"robots", r.reached}, {"of", r.with_target}}},
      {"robots", robots},
      {"decision",
       {{"iterations", r.decision.iterations},
        {"sim_time_s", r.decision.sim_time_s},
        {"wall_time_s", r.decision.wall_time_s},
        {"retries",
         {{"host_resends", r.decision.host_resends},
          {"where_repeats", r.decision.where_repeats},
          {"what_repeats", r.decision.what_repeats},
          {"pulled_in", r.decision.pulled_in}}}}},
      {"messages",
       {{"total", r.messages.total},
        {"by_type", r.messages.by_type},
        {"by_transport", r.messages.by_transport},
        {"bytes", r.messages.bytes},
        {"dropped", r.messages.dropped},
        {"rejected", r.messages.rejected}}},
      {"collisions", collisions},
      {"falls", falls},
      {"cost",
       {{"chosen_m", r.cost.chosen_m},
        {"optimal_m", r.cost.optimal_m},
        {"gap_m", r.cost.gap_m},
        {"gap_ratio", r.cost.gap_ratio}}},
      {"sim_time_s", r.sim_time_s},
      {"wall_time_s", r.wall_time_s},
      {"rtf", r.rtf},
      {"watchdog_fires", r.watchdog_fires},
      {"mission", mission_json(r.mission)},
  };
  if (r.physics.tiles > 1) {  // a one-model run's result reads as it always did
    out["physics"] = {{"tiles", r.physics.tiles},
                      {"layout", r.physics.layout},
                      {"handovers", r.physics.handovers},
                      {"regrown", r.physics.regrown}};
  }
  if (r.messages.auth) {  // a keyed run only: an unkeyed run's result reads as it always did
    const AuthOut& a = *r.messages.auth;
    out["messages"]["auth"] = {{"mode", a.mode},
                               {"refused", a.refused},
                               {"refused_by", a.refused_by},
                               {"untagged", a.untagged}};
  }
  if (r.radio) out["radio"] = to_json(*r.radio);  // a perfect radio's result reads as before
  return out;
}

void write_result_json(const EpisodeResult& r, const std::string& dir) {
  std::filesystem::create_directories(dir);
  write_json_file((std::filesystem::path(dir) / "result.json").string(), to_json(r));
}

const std::vector<std::string>& run_dependent_fields() {
  static const std::vector<std::string> fields = {"/wall_time_s", "/rtf", "/decision/wall_time_s",
                                                  "/scenario/outputs/dir"};
  return fields;
}

json without_run_dependent(const json& result) {
  json copy = result;
  for (const std::string& p : run_dependent_fields()) {
    const json::json_pointer ptr(p);
    if (copy.contains(ptr)) {
      const json::json_pointer parent = ptr.parent_pointer();
      copy.at(parent).erase(ptr.back());
    }
  }
  return copy;
}

}  // namespace garcia::episode
