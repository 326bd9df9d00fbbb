#include "view/mcap_export.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

#include "mcap/writer.h"
#include "view/arena_geometry.h"
#include "view/episode_files.h"
#include "view/mcap_scene.h"

namespace garcia::view {

using nlohmann::json;

namespace {

// One message before writing: channel, time in seconds, JSON payload.
struct Pending {
  std::uint16_t channel;
  double t;
  std::string data;
};

std::uint64_t nanos(double t) {
  return t <= 0 ? 0 : static_cast<std::uint64_t>(std::llround(t * 1e9));
}

std::optional<double> time_of(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

// The state names of every target at t: hidden, open, assigned, served or cancelled.
std::vector<std::string> target_states(const EpisodeFiles& f, const json& mt,
                                       const std::map<int, double>& cancelled, double t) {
  std::vector<std::string> out;
  for (std::size_t j = 0; j < f.scenario.targets.size(); ++j) {
    const json g = j < mt.size() ? mt[j] : json::object();
    const auto served = time_of(g, "served_s"), assigned = time_of(g, "first_assigned_s");
    const auto c = cancelled.find(static_cast<int>(j));
    if (served && t >= *served) out.push_back("served");
    else if (c != cancelled.end() && t >= c->second) out.push_back("cancelled");
    else if (t < g.value("appear_s", 0.0)) out.push_back("hidden");
    else if (assigned && t >= *assigned) out.push_back("assigned");
    else out.push_back("open");
  }
  return out;
}

// Scene updates: the arena at 0 s (with the targets), then the targets at each state change.
void scene_messages(const EpisodeFiles& f, const ArenaGeometry& a, std::uint16_t ch,
                    std::vector<Pending>* out) {
  const json mt = f.result.value("mission", json::object()).value("targets", json::array());
  std::map<int, double> cancelled;
  std::set<double> changes = {0.0};
  for (const episode::EventSpec& e : f.scenario.events) {
    if (e.kind == episode::EventKind::kCancel && !cancelled.count(e.target)) {
      cancelled[e.target] = e.at_s;
      changes.insert(e.at_s);
    }
  }
  for (const json& g : mt) {
    for (const char* k : {"appear_s", "first_assigned_s", "served_s"}) {
      if (const auto t = time_of(g, k)) changes.insert(*t);
    }
  }
  for (const double t : changes) {
    json update = {{"deletions", json::array()}, {"entities", json::array()}};
    if (t == 0.0) update["entities"].push_back(arena_entity(a));
    update["entities"].push_back(targets_entity(t, a, f, target_states(f, mt, cancelled, t)));
    out->push_back({ch, t, update.dump()});
  }
}

json event(double t, const std::string& kind, int robot, int target, const std::string& detail) {
  return {{"t", t}, {"kind", kind}, {"robot", robot}, {"target", target}, {"detail", detail}};
}

json log_entry(double t, int level, const std::string& name, const std::string& message) {
  return {{"timestamp", foxglove_time(t)}, {"level", level}, {"message", message},
          {"name", name}, {"file", ""}, {"line", 0}};
}

// Mission events (targets, scenario events, failures) and log lines (decision, collisions,
// falls, behaviour stops, the outcome).
void event_and_log_messages(const EpisodeFiles& f, std::uint16_t ev, std::uint16_t log,
                            std::vector<Pending>* out) {
  const json mission = f.result.value("mission", json::object());
  for (const json& g : mission.value("targets", json::array())) {
    const int j = g.value("index", -1);
    out->push_back({ev, g.value("appear_s", 0.0), event(g.value("appear_s", 0.0), "appear", -1, j, "").dump()});
    if (const auto t = time_of(g, "first_assigned_s")) out->push_back({ev, *t, event(*t, "assigned", -1, j, "").dump()});
    if (const auto t = time_of(g, "served_s")) {
      const int by = g.value("served_by", json(-1)).is_number() ? g["served_by"].get<int>() : -1;
      out->push_back({ev, *t, event(*t, "served", by, j, "").dump()});
    }
  }
  for (const json& e : f.result["scenario"].value("events", json::array())) {
    const double t = e.value("at_s", 0.0);
    out->push_back({ev, t, event(t, e.value("kind", "?"), e.value("robot", -1), e.value("target", -1), e.dump()).dump()});
  }
  for (const json& r : mission.value("robots", json::array())) {
    const int i = r.value("index", -1);
    if (const auto t = time_of(r, "failed_s")) {
      out->push_back({ev, *t, event(*t, "failed", i, -1, "").dump()});
      out->push_back({log, *t, log_entry(*t, 4, "r" + std::to_string(i), "robot failed").dump()});
    }
    for (const json& s : r.value("stops", json::array())) {
      const double t = s.value("ended_s", 0.0);
      out->push_back({log, t, log_entry(t, 3, "r" + std::to_string(i),
                                        "stopped by " + s.value("status", "?") + " on the drive to t" +
                                            std::to_string(s.value("task", -1))).dump()});
    }
  }
  for (const json& c : f.result.value("collisions", json::array())) {
    const double t = c.value("time_s", 0.0);
    out->push_back({log, t, log_entry(t, 3, c.value("a", ""), "collision with " + c.value("b", "")).dump()});
  }
  for (const json& c : f.result.value("falls", json::array())) {
    const double t = c.value("time_s", 0.0);
    out->push_back({log, t, log_entry(t, 4, c.value("robot", ""), "fell").dump()});
  }
  const double decided = f.result.value("decision", json::object()).value("sim_time_s", 0.0);
  out->push_back({log, decided, log_entry(decided, 2, "host", "decision phase ended").dump()});
  const double end = f.result.value("sim_time_s", 0.0);
  const std::string outcome = f.result.value("outcome", "");
  const std::string reason = f.result.value("reason", "");
  out->push_back({log, end, log_entry(end, outcome == "completed" ? 2 : 4, "episode",
                                      outcome + (reason.empty() ? "" : ": " + reason)).dump()});
}

}  // namespace

McapExportReport write_episode_mcap(const std::string& dir, const std::string& path,
                                    const McapExportOptions& options) {
  const EpisodeFiles f = read_episode_dir(dir);
  const ArenaGeometry arena = arena_geometry(f.scenario, options.models_dir);
  mcap::Writer::Options wo;
  wo.compression = options.compression;
  wo.chunk_size = options.chunk_size;
  mcap::Writer w(path, wo);
  auto schema = [&](const char* name) { return w.add_schema(name, "jsonschema", mcap_schema(name)); };
  const std::uint16_t pose_schema = schema("foxglove.PoseInFrame");
  const std::uint16_t scene_schema = schema("foxglove.SceneUpdate");
  const std::uint16_t log_schema = schema("foxglove.Log");
  const std::uint16_t proto_schema = schema("garcia.ProtocolMessage");
  const std::uint16_t event_schema = schema("garcia.MissionEvent");
  std::vector<std::uint16_t> pose_ch, odom_ch;
  const json robots = f.result.value("robots", json::array());
  for (std::size_t i = 0; i < f.scenario.robots.size(); ++i) {
    const std::string r = "r" + std::to_string(i);
    const std::string address = i < robots.size() ? robots[i].value("address", "") : "";
    pose_ch.push_back(w.add_channel(pose_schema, "/robots/" + r + "/pose", "json",
                                    {{"robot", std::to_string(i)}, {"address", address}, {"source", "ground truth"}}));
    odom_ch.push_back(w.add_channel(pose_schema, "/robots/" + r + "/odometry", "json",
                                    {{"robot", std::to_string(i)}, {"address", address}, {"source", "odometry"}}));
  }
  const std::uint16_t scene_ch = w.add_channel(scene_schema, "/scene", "json");
  const std::uint16_t proto_ch = w.add_channel(proto_schema, "/protocol", "json");
  const std::uint16_t log_ch = w.add_channel(log_schema, "/log", "json");
  const std::uint16_t event_ch = w.add_channel(event_schema, "/mission/events", "json");

  std::vector<Pending> all;
  for (const episode::TrajectorySample& s : f.samples) {
    if (s.robot < 0 || static_cast<std::size_t>(s.robot) >= pose_ch.size()) continue;
    const auto i = static_cast<std::size_t>(s.robot);
    all.push_back({pose_ch[i], s.t, pose_in_frame(s.t, s.x, s.y, s.yaw).dump()});
    all.push_back({odom_ch[i], s.t, pose_in_frame(s.t, s.odom_x, s.odom_y, s.odom_yaw).dump()});
  }
  scene_messages(f, arena, scene_ch, &all);
  for (const TapLine& m : f.messages) {
    all.push_back({proto_ch, m.sim_s, protocol_message(m).dump(-1, ' ', false, json::error_handler_t::replace)});
  }
  event_and_log_messages(f, event_ch, log_ch, &all);
  std::stable_sort(all.begin(), all.end(), [](const Pending& a, const Pending& b) { return a.t < b.t; });
  for (const Pending& p : all) w.write(p.channel, nanos(p.t), nanos(p.t), p.data);
  w.close();
  McapExportReport report;
  const mcap::Statistics& st = w.statistics();
  report.messages = st.message_count;
  report.chunks = st.chunk_count;
  auto topic = [&](std::uint16_t ch) -> std::string {
    for (std::size_t i = 0; i < pose_ch.size(); ++i) {
      if (pose_ch[i] == ch) return "/robots/r" + std::to_string(i) + "/pose";
      if (odom_ch[i] == ch) return "/robots/r" + std::to_string(i) + "/odometry";
    }
    return ch == scene_ch ? "/scene" : ch == proto_ch ? "/protocol" : ch == log_ch ? "/log" : "/mission/events";
  };
  for (const auto& [ch, n] : st.channel_counts) report.per_topic[topic(ch)] = n;
  return report;
}

}  // namespace garcia::view
