#include "view/replay_data.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <string>
#include <vector>

namespace garcia::view {

using nlohmann::json;

namespace {

// A string table: each distinct text once, records hold its index.
class Table {
 public:
  int index(const std::string& s) {
    const auto [it, fresh] = ids_.emplace(s, static_cast<int>(names_.size()));
    if (fresh) names_.push_back(s);
    return it->second;
  }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::map<std::string, int> ids_;
  std::vector<std::string> names_;
};

json value_or_null(const json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() ? json(nullptr) : *it;
}

json geometry_json(const ArenaGeometry& a) {
  json blocked = json::array();
  for (const Cell& c : a.blocked) blocked.push_back({c.row, c.col});
  json geoms = json::array();
  for (const FloorShape& f : a.shapes) {
    char rgb[8];
    auto byte = [](float v) { return static_cast<int>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
    std::snprintf(rgb, sizeof rgb, "#%02x%02x%02x", byte(f.rgba[0]), byte(f.rgba[1]),
                  byte(f.rgba[2]));
    json g = {{"name", f.name}, {"shape", f.shape}, {"x", f.x}, {"y", f.y}, {"yaw", f.yaw},
              {"rgb", rgb}};
    if (f.shape == "box") {
      g["hx"] = f.hx;
      g["hy"] = f.hy;
    } else {
      g["r"] = f.r;
    }
    geoms.push_back(g);
  }
  const maps::GridSpec& g = a.grid;
  return {{"grid",
           {{"rows", g.rows}, {"cols", g.cols}, {"square", g.square}, {"x0", g.origin_x},
            {"y0", g.origin_y}}},
          {"blocked", blocked},
          {"geoms", geoms}};
}

// Targets with their centres and mission times (appear, first assigned, served, cancelled).
json targets_json(const EpisodeFiles& f, const maps::GridSpec& grid) {
  const json& mission = f.result.value("mission", json::object());
  const json& mt = mission.value("targets", json::array());
  std::map<int, double> cancelled;
  for (const episode::EventSpec& e : f.scenario.events) {
    if (e.kind == episode::EventKind::kCancel && !cancelled.count(e.target)) {
      cancelled[e.target] = e.at_s;
    }
  }
  json out = json::array();
  for (std::size_t j = 0; j < f.scenario.targets.size(); ++j) {
    const Cell c = f.scenario.targets[j];
    const int idx = static_cast<int>(j);
    json t = {{"index", idx},          {"row", c.row},
              {"col", c.col},          {"x", grid.cell_center_x(c.col)},
              {"y", grid.cell_center_y(c.row)}, {"appear_s", 0.0},
              {"assigned_s", nullptr}, {"served_s", nullptr},
              {"served_by", nullptr},  {"cancelled_s", nullptr}};
    if (j < mt.size() && mt[j].is_object()) {
      t["appear_s"] = mt[j].value("appear_s", 0.0);
      t["assigned_s"] = value_or_null(mt[j], "first_assigned_s");
      t["served_s"] = value_or_null(mt[j], "served_s");
      t["served_by"] = value_or_null(mt[j], "served_by");
    }
    if (cancelled.count(idx)) t["cancelled_s"] = cancelled[idx];
    out.push_back(t);
  }
  return out;
}

// Robots: address, decided target, final view, mission tasks and failure time.
json robots_json(const EpisodeFiles& f) {
  const json& rr = f.result.value("robots", json::array());
  const json& mr = f.result.value("mission", json::object()).value("robots", json::array());
  json out = json::array();
  for (std::size_t i = 0; i < f.scenario.robots.size(); ++i) {
    json r = {{"index", static_cast<int>(i)}, {"address", ""}, {"target", nullptr},
              {"view", json::array()},        {"tasks", json::array()}, {"failed_s", nullptr}};
    if (i < rr.size() && rr[i].is_object()) {
      r["address"] = rr[i].value("address", "");
      r["target"] = value_or_null(rr[i], "target");
      r["view"] = rr[i].value("view", json::array());
    }
    if (i < mr.size() && mr[i].is_object()) {
      r["tasks"] = mr[i].value("tasks", json::array());
      r["failed_s"] = value_or_null(mr[i], "failed_s");
    }
    out.push_back(r);
  }
  return out;
}

// One object of column arrays per robot, samples in time order.
json trajectories_json(const EpisodeFiles& f) {
  const std::size_t n = f.scenario.robots.size();
  std::vector<json> per(n);
  for (json& j : per) {
    j = {{"t", json::array()},  {"x", json::array()},  {"y", json::array()},
         {"yaw", json::array()}, {"ox", json::array()}, {"oy", json::array()},
         {"oyaw", json::array()}};
  }
  for (const episode::TrajectorySample& s : f.samples) {
    if (s.robot < 0 || static_cast<std::size_t>(s.robot) >= n) continue;
    json& j = per[static_cast<std::size_t>(s.robot)];
    j["t"].push_back(s.t);
    j["x"].push_back(s.x);
    j["y"].push_back(s.y);
    j["yaw"].push_back(s.yaw);
    j["ox"].push_back(s.odom_x);
    j["oy"].push_back(s.odom_y);
    j["oyaw"].push_back(s.odom_yaw);
  }
  return per;
}

// Messages as columns in time order (stable: file order within one time), endpoint lanes
// (host, robots by index, any other address), and the string tables.
void messages_json(const EpisodeFiles& f, const json& robots, json* out) {
  Table endpoints, types, verdicts, reasons;
  const std::string host = f.scenario.network.host_address;
  endpoints.index(host);
  std::vector<int> robot_ep;
  for (const json& r : robots) robot_ep.push_back(endpoints.index(r["address"].get<std::string>()));
  for (const char* v : {"sent", "send_failed", "received", "own", "dropped", "delayed",
                        "duplicated", "rejected", "ignored"}) {
    verdicts.index(v);
  }
  std::vector<std::size_t> order(f.messages.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return f.messages[a].sim_s < f.messages[b].sim_s;
  });
  json t = json::array(), at = json::array(), src = json::array(), dst = json::array(),
       type = json::array(), verdict = json::array(), tr = json::array(), bytes = json::array(),
       reason = json::array();
  for (const std::size_t k : order) {
    const TapLine& m = f.messages[k];
    t.push_back(m.sim_s);
    at.push_back(endpoints.index(m.at));
    src.push_back(endpoints.index(m.src));
    dst.push_back(endpoints.index(m.dst));
    type.push_back(types.index(m.type));
    verdict.push_back(verdicts.index(m.verdict));
    tr.push_back(m.transport == "tcp" ? 1 : 0);
    bytes.push_back(m.bytes);
    reason.push_back(m.reason.empty() ? -1 : reasons.index(m.reason));
  }
  (*out)["msgs"] = {{"t", t},       {"at", at},           {"src", src},
                    {"dst", dst},   {"type", type},       {"verdict", verdict},
                    {"tr", tr},     {"bytes", bytes},     {"reason", reason}};
  json lanes = json::array();
  lanes.push_back({{"ep", 0}, {"label", "host"}, {"robot", -1}});
  for (std::size_t i = 0; i < robot_ep.size(); ++i) {
    lanes.push_back({{"ep", robot_ep[i]}, {"label", "r" + std::to_string(i)},
                     {"robot", static_cast<int>(i)}});
  }
  const std::vector<std::string>& names = endpoints.names();
  for (std::size_t e = robot_ep.size() + 1; e < names.size(); ++e) {
    if (names[e] == f.scenario.network.broadcast) continue;  // a destination, not a lane
    lanes.push_back({{"ep", static_cast<int>(e)}, {"label", names[e]}, {"robot", -1}});
  }
  (*out)["lanes"] = lanes;
  (*out)["robot_endpoint"] = robot_ep;
  (*out)["endpoints"] = names;
  (*out)["types"] = types.names();
  (*out)["verdicts"] = verdicts.names();
  (*out)["reasons"] = reasons.names();
}

}  // namespace

json replay_data(const EpisodeFiles& f, const ArenaGeometry& arena) {
  const episode::Scenario& s = f.scenario;
  const json& sj = f.result["scenario"];
  json d = geometry_json(arena);
  d["format"] = "garcia-arena replay 1";
  d["name"] = s.name;
  d["outcome"] = f.result.value("outcome", "");
  d["reason"] = f.result.value("reason", "");
  d["allocator"] = s.allocator.name;
  d["planner"] = s.planner;
  d["replan"] = sj.value("mission", json::object()).value("replan", "none");
  d["serve_radius_m"] = s.mission.serve_radius_m > 0 ? s.mission.serve_radius_m : s.reach_radius_m;
  d["targets"] = targets_json(f, arena.grid);
  d["robots"] = robots_json(f);
  d["traj"] = trajectories_json(f);
  messages_json(f, d["robots"], &d);
  // The team's first decision: the earliest first assignment of a target, else the decision
  // phase's end.
  double decision = f.result.value("decision", json::object()).value("sim_time_s", 0.0);
  for (const json& t : d["targets"]) {
    if (t["assigned_s"].is_number()) decision = std::min(decision, t["assigned_s"].get<double>());
  }
  d["decision_s"] = decision;
  double t_end = f.result.value("sim_time_s", 0.0);
  if (!f.samples.empty()) t_end = std::max(t_end, f.samples.back().t);
  if (!f.messages.empty()) {
    for (const TapLine& m : f.messages) t_end = std::max(t_end, m.sim_s);
  }
  d["t_end"] = t_end;
  return d;
}

}  // namespace garcia::view
