#include "episode/sweep_summary.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace garcia::episode {

using nlohmann::json;

namespace {

double num(const json& j, const char* a, const char* b = nullptr) {
  const json* p = &j;
  if (!p->is_object() || !p->contains(a)) return 0;
  p = &(*p)[a];
  if (b != nullptr) {
    if (!p->is_object() || !p->contains(b)) return 0;
    p = &(*p)[b];
  }
  return p->is_number() ? p->get<double>() : 0;
}

std::string fmt(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// "true", "false", or "n/a" for a null (not every robot decided) or missing field.
std::string flag(const json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_boolean()) return "n/a";
  return j[key].get<bool>() ? "true" : "false";
}

// result.json's reached.robots / reached.of (0 when absent).
int reached_field(const json& j, const char* key) {
  return static_cast<int>(num(j, "reached", key));
}

// Worst final distance to the target cell centre over the robots that had a target.
double max_distance(const json& result) {
  double worst = 0;
  if (!result.is_object() || !result.contains("robots")) return 0;
  for (const json& r : result["robots"]) {
    if (r.contains("distance_to_target_m") && r["distance_to_target_m"].is_number()) {
      worst = std::max(worst, r["distance_to_target_m"].get<double>());
    }
  }
  return worst;
}

// result.json's mission.<key> as a CSV field: "" when null or absent.
std::string mission_field(const json& j, const char* key) {
  if (!j.contains("mission") || !j["mission"].is_object()) return "";
  const json& m = j["mission"];
  return m.contains(key) && m[key].is_number() ? fmt(m[key].get<double>()) : "";
}

// Wasted travel of the whole team (mission.robots[].wasted_m summed).
double team_wasted(const json& j) {
  double sum = 0;
  if (!j.contains("mission") || !j["mission"].is_object()) return 0;
  for (const json& r : j["mission"].value("robots", json::array())) sum += r.value("wasted_m", 0.0);
  return sum;
}

}  // namespace

bool ran_to_outcome(const SweepRow& r) {
  return r.exit_code >= 0 && r.result.is_object();
}

std::string row_outcome(const SweepRow& r) {
  if (ran_to_outcome(r)) {
    const json& o = r.result.contains("outcome") ? r.result["outcome"] : json();
    return o.is_string() ? o.get<std::string>() : "failed";
  }
  return r.exit_code >= 0 ? "failed" : "crashed";
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void write_summary_csv(const std::vector<SweepRow>& rows, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "episode,allocator,robots,targets,seed,loss,outcome,exit_code,reason,agreement,valid,"
         "cost_chosen_m,cost_optimal_m,cost_gap_m,cost_gap_ratio,decision_iterations,"
         "decision_sim_s,decision_wall_s,messages,bytes,dropped,collisions,falls,"
         "max_distance_to_target_m,sim_time_s,wall_time_s,rtf,dir,reached,with_target,planner,"
         "arena,robot_collisions,path_m,reach_s,makespan_s,latency_mean_s,latency_max_s,wait_mean_"
         "s,"
         "wasted_m,rounds,interruptions,messages_per_served,replan,radio_range\n";
  for (const SweepRow& r : rows) {
    const SweepEpisode& e = r.episode;
    const json& j = r.result;
    const bool have = j.is_object();
    const std::string outcome = row_outcome(r);
    out << csv_field(e.id) << ',' << csv_field(e.allocator) << ',' << e.robots << ',' << e.targets
        << ',' << e.seed << ',' << fmt(e.loss) << ',' << outcome << ',' << r.exit_code << ','
        << csv_field(r.reason) << ',' << (have ? flag(j, "agreement") : "") << ','
        << (have ? flag(j, "valid") : "") << ',';
    if (have) {
      // Without a decision there is no chosen assignment: no cost and no gap (result.json's
      // chosen_m is 0 then, which would make the gap -optimal).
      const bool decided = !(j.contains("agreement") && j["agreement"].is_null());
      const auto cost = [&](const char* k) { return decided ? fmt(num(j, "cost", k)) : ""; };
      out << cost("chosen_m") << ',' << fmt(num(j, "cost", "optimal_m")) << ',' << cost("gap_m")
          << ',' << cost("gap_ratio") << ','
          << fmt(num(j, "decision", "iterations")) << ',' << fmt(num(j, "decision", "sim_time_s"))
          << ',' << fmt(num(j, "decision", "wall_time_s")) << ','
          << fmt(num(j, "messages", "total")) << ',' << fmt(num(j, "messages", "bytes")) << ','
          << fmt(num(j, "messages", "dropped")) << ','
          << (j.contains("collisions") ? j["collisions"].size() : 0) << ','
          << (j.contains("falls") ? j["falls"].size() : 0) << ',' << fmt(max_distance(j)) << ','
          << fmt(num(j, "sim_time_s")) << ',' << fmt(num(j, "wall_time_s")) << ','
          << fmt(num(j, "rtf"));
    } else {
      out << ",,,,,,,,,,,,,,,,";
    }
    out << ',' << csv_field(e.scenario.outputs.dir) << ',';
    if (have) {
      out << reached_field(j, "robots") << ',' << reached_field(j, "of");
    } else {
      out << ',';
    }
    out << ',' << csv_field(e.planner) << ',' << csv_field(e.arena) << ',';
    if (have) {
      const EpisodeMetrics m = episode_metrics(j);
      out << m.robot_collisions << ',' << (m.path_m >= 0 ? fmt(m.path_m) : "") << ','
          << (m.reach_s >= 0 ? fmt(m.reach_s) : "");
      for (const char* k : {"makespan_s", "latency_mean_s", "latency_max_s", "wait_mean_s"}) {
        out << ',' << mission_field(j, k);
      }
      out << ',' << fmt(team_wasted(j));
      for (const char* k : {"rounds", "interruptions", "messages_per_served"}) {
        out << ',' << mission_field(j, k);
      }
    } else {
      out << ",,,,,,,,,,";
    }
    out << ',' << csv_field(e.replan) << ',' << (e.radio_range > 0 ? fmt(e.radio_range) : "")
        << '\n';
  }
  if (!out) throw std::runtime_error("error writing " + path);
}

}  // namespace garcia::episode
