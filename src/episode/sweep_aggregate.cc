#include "episode/sweep_aggregate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "episode/sweep_summary.h"

namespace garcia::episode {

using nlohmann::json;

namespace {

// Two-sided 95% quantiles of Student's t for 1..30 degrees of freedom; above, the normal 1.96.
double t975(int dof) {
  static constexpr double kT[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                  2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                  2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                  2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof < 1) return 0;
  return dof <= 30 ? kT[dof - 1] : 1.96;
}

// j[a][b] as a number, or NaN when absent or not a number (null: not every robot decided).
double field(const json& j, const char* a, const char* b) {
  if (!j.is_object() || !j.contains(a) || !j[a].is_object() || !j[a].contains(b)) return NAN;
  const json& v = j[a][b];
  return v.is_number() ? v.get<double>() : NAN;
}

// Body names of the episode's robots (r0, r1, ...): a collision between two is robot-robot.
bool is_robot(const json& name, std::size_t robots) {
  if (!name.is_string()) return false;
  const std::string s = name.get<std::string>();
  if (s.size() < 2 || s[0] != 'r') return false;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
  }
  return std::stoul(s.substr(1)) < robots;
}

// Per-episode values gathered for a group before they are described.
struct Samples {
  std::vector<double> gap_m, gap_ratio, decision_sim_s, decision_wall_s, messages, collisions,
      robot_collisions, path_m, reach_s, makespan_s, latency_mean_s, wasted_m;
};

void add_episode(const json& j, Samples* s) {
  auto push = [](std::vector<double>* v, double x) {
    if (std::isfinite(x)) v->push_back(x);
  };
  // A gap only where every robot decided (agreement not null): else result.json's chosen cost
  // is 0 and the "gap" -optimal, which pulled group means below 0.
  if (!(j.contains("agreement") && j["agreement"].is_null())) {
    push(&s->gap_m, field(j, "cost", "gap_m"));
    push(&s->gap_ratio, field(j, "cost", "gap_ratio"));
  }
  push(&s->decision_sim_s, field(j, "decision", "sim_time_s"));
  push(&s->decision_wall_s, field(j, "decision", "wall_time_s"));
  push(&s->messages, field(j, "messages", "total"));
  const EpisodeMetrics m = episode_metrics(j);
  s->collisions.push_back(m.collisions);
  s->robot_collisions.push_back(m.robot_collisions);
  if (m.path_m >= 0) s->path_m.push_back(m.path_m);
  if (m.reach_s >= 0) s->reach_s.push_back(m.reach_s);
  push(&s->makespan_s, field(j, "mission", "makespan_s"));
  push(&s->latency_mean_s, field(j, "mission", "latency_mean_s"));
  if (j.contains("mission") && j["mission"].is_object()) {
    double wasted = 0;
    for (const json& r : j["mission"].value("robots", json::array())) {
      wasted += r.value("wasted_m", 0.0);
    }
    s->wasted_m.push_back(wasted);
  }
}

int reached_count(const json& j, const char* key) {
  const double v = field(j, "reached", key);
  return std::isfinite(v) ? static_cast<int>(v) : 0;
}

std::string fmt(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

EpisodeMetrics episode_metrics(const json& j) {
  EpisodeMetrics m;
  if (!j.is_object()) return m;
  const json robots = j.value("robots", json::array());
  const json contacts = j.value("collisions", json::array());
  m.collisions = static_cast<int>(contacts.size());
  for (const json& c : contacts) {
    if (c.is_object() && is_robot(c.value("a", json()), robots.size()) &&
        is_robot(c.value("b", json()), robots.size())) {
      ++m.robot_collisions;
    }
  }
  double path = 0, reach = 0;
  int with_target = 0, reached = 0;
  for (const json& r : robots) {
    if (!r.is_object()) continue;
    const json t = r.value("target", json());
    if (!t.is_number_integer() || t.get<int>() < 0) continue;
    ++with_target;
    if (r.contains("path_length_m") && r["path_length_m"].is_number()) {
      path += r["path_length_m"].get<double>();
    }
    const json ok = r.value("reached", json());
    if (ok.is_boolean() && ok.get<bool>() && r.contains("arrival_s") &&
        r["arrival_s"].is_number()) {
      reach += r["arrival_s"].get<double>();
      ++reached;
    }
  }
  if (with_target > 0) m.path_m = path / with_target;
  if (reached > 0) m.reach_s = reach / reached;
  return m;
}

Stat describe(const std::vector<double>& v) {
  Stat s;
  s.n = static_cast<int>(v.size());
  if (s.n == 0) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(ss / (s.n - 1));
  s.ci95 = t975(s.n - 1) * s.sd / std::sqrt(static_cast<double>(s.n));
  return s;
}

std::string GroupAggregate::failures_text() const {
  std::string out;
  for (const auto& [outcome, n] : failure_outcomes) {
    out += (out.empty() ? "" : "; ") + outcome + " " + std::to_string(n);
  }
  return out;
}

double GroupAggregate::reached_pct() const {
  return robots_with_target > 0 ? 100.0 * robots_reached / robots_with_target : 0;
}

double GroupAggregate::agreement_pct() const {
  return with_result > 0 ? 100.0 * agreed / with_result : 0;
}

double GroupAggregate::valid_pct() const {
  return with_result > 0 ? 100.0 * valid / with_result : 0;
}

std::vector<GroupAggregate> aggregate(const std::vector<SweepRow>& rows) {
  std::vector<GroupAggregate> agg;
  std::vector<Samples> samples;
  for (const SweepRow& r : rows) {
    const SweepEpisode& e = r.episode;
    auto it = std::find_if(agg.begin(), agg.end(), [&](const GroupAggregate& a) {
      return a.allocator == e.allocator && a.replan == e.replan && a.planner == e.planner &&
             a.arena == e.arena &&
             a.robots == e.robots && a.targets == e.targets && a.loss == e.loss &&
             a.radio_range == e.radio_range;
    });
    if (it == agg.end()) {
      GroupAggregate g;
      g.allocator = e.allocator;
      g.planner = e.planner;
      g.replan = e.replan;
      g.arena = e.arena;
      g.robots = e.robots;
      g.targets = e.targets;
      g.loss = e.loss;
      g.radio_range = e.radio_range;
      agg.push_back(g);
      samples.emplace_back();
      it = agg.end() - 1;
    }
    Samples& s = samples[static_cast<std::size_t>(it - agg.begin())];
    ++it->episodes;
    const bool have = r.result.is_object();
    const std::string outcome = row_outcome(r);  // the word summary.csv's row says too
    if (outcome == "crashed") ++it->crashed;
    if (!ran_to_outcome(r) && outcome == "failed") ++it->failed;
    if (r.exit_code == 0 && outcome == "completed") {
      ++it->completed;
    } else {
      ++it->failures;
      ++it->failure_outcomes[outcome];
    }
    if (!have) continue;
    if (outcome == "not_reached") ++it->not_reached;
    const auto flag = [&](const char* k) -> std::optional<bool> {
      if (!r.result.contains(k) || !r.result[k].is_boolean()) return std::nullopt;
      return r.result[k].get<bool>();
    };
    if (flag("valid") == false) ++it->invalid;
    ++it->with_result;
    if (flag("agreement") == true) ++it->agreed;
    if (flag("valid") == true) ++it->valid;
    it->robots_reached += reached_count(r.result, "robots");
    it->robots_with_target += reached_count(r.result, "of");
    if (ran_to_outcome(r)) add_episode(r.result, &s);
  }
  for (std::size_t i = 0; i < agg.size(); ++i) {
    GroupAggregate& a = agg[i];
    const Samples& s = samples[i];
    a.gap_m = describe(s.gap_m);
    a.gap_ratio = describe(s.gap_ratio);
    a.decision_sim_s = describe(s.decision_sim_s);
    a.decision_wall_s = describe(s.decision_wall_s);
    a.messages = describe(s.messages);
    a.collisions = describe(s.collisions);
    a.robot_collisions = describe(s.robot_collisions);
    a.path_m = describe(s.path_m);
    a.reach_s = describe(s.reach_s);
    a.makespan_s = describe(s.makespan_s);
    a.latency_mean_s = describe(s.latency_mean_s);
    a.wasted_m = describe(s.wasted_m);
  }
  return agg;
}

void write_aggregate_csv(const std::vector<GroupAggregate>& agg, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  static const char* kStats[] = {"gap_m",    "gap_ratio",  "decision_sim_s",   "decision_wall_s",
                                 "messages", "collisions", "robot_collisions", "path_m",
                                 "reach_s",  "makespan_s", "latency_mean_s",   "wasted_m"};
  out << "allocator,planner,arena,robots,targets,loss,episodes,completed,failures,not_reached,"
         "failed,crashed,invalid,robots_reached,robots_with_target,reached_pct";
  for (const char* s : kStats)
    out << ',' << s << "_n," << s << "_mean," << s << "_sd," << s << "_ci95";
  out << ",failure_outcomes,replan,radio_range,agreement_pct,valid_pct\n";
  for (const GroupAggregate& a : agg) {
    out << csv_field(a.allocator) << ',' << csv_field(a.planner) << ',' << csv_field(a.arena) << ','
        << a.robots << ',' << a.targets << ',' << fmt(a.loss) << ',' << a.episodes << ','
        << a.completed << ',' << a.failures << ',' << a.not_reached << ',' << a.failed << ','
        << a.crashed << ',' << a.invalid << ',' << a.robots_reached << ',' << a.robots_with_target << ','
        << fmt(a.reached_pct());
    for (const Stat* s : {&a.gap_m, &a.gap_ratio, &a.decision_sim_s, &a.decision_wall_s,
                          &a.messages, &a.collisions, &a.robot_collisions, &a.path_m, &a.reach_s,
                          &a.makespan_s, &a.latency_mean_s, &a.wasted_m}) {
      out << ',' << s->n << ',' << fmt(s->mean) << ',' << fmt(s->sd) << ',' << fmt(s->ci95);
    }
    out << ',' << csv_field(a.failures_text()) << ',' << csv_field(a.replan) << ','
        << (a.radio_range > 0 ? fmt(a.radio_range) : "") << ',' << fmt(a.agreement_pct()) << ','
        << fmt(a.valid_pct()) << '\n';
  }
  if (!out) throw std::runtime_error("error writing " + path);
}

std::string format_aggregate_table(const std::vector<GroupAggregate>& agg) {
  // Which axes vary between groups: only those name a group in the table.
  auto varies = [&](auto get) {
    for (const GroupAggregate& a : agg) {
      if (get(a) != get(agg.front())) return true;
    }
    return false;
  };
  const bool v_replan = !agg.empty() && varies([](const auto& a) { return a.replan; });
  const bool v_planner = !agg.empty() && varies([](const auto& a) { return a.planner; });
  const bool v_arena = !agg.empty() && varies([](const auto& a) { return a.arena; });
  const bool v_robots = !agg.empty() && varies([](const auto& a) { return a.robots; });
  const bool v_targets = !agg.empty() && varies([](const auto& a) { return a.targets; });
  const bool v_loss = !agg.empty() && varies([](const auto& a) { return a.loss; });
  const bool v_range = !agg.empty() && varies([](const auto& a) { return a.radio_range; });
  std::vector<std::string> names;
  std::size_t width = 5;
  for (const GroupAggregate& a : agg) {
    std::string n = a.allocator;
    if (v_replan) n += " " + a.replan;
    if (v_planner) n += " " + a.planner;
    if (v_arena) n += " " + a.arena;
    if (v_robots) n += " r" + std::to_string(a.robots);
    if (v_targets) n += " t" + std::to_string(a.targets);
    if (v_loss) n += " l" + fmt(a.loss);
    if (v_range) n += " " + fmt(a.radio_range) + "m";
    width = std::max(width, n.size());
    names.push_back(n);
  }
  std::string out;
  char line[512];
  const int w = static_cast<int>(width);
  // A mission sweep (any group replans) is compared by the mission's totals: its one-shot
  // columns (gap, reach time) would describe each mission's last round only.
  const bool missions = std::any_of(agg.begin(), agg.end(), [](const GroupAggregate& a) {
    return !a.replan.empty() && a.replan != "none";
  });
  if (missions) {
    std::snprintf(line, sizeof line, "%-*s %8s %9s %6s %8s %8s %10s %9s %10s %9s %10s %8s\n", w,
                  "group", "episodes", "completed", "failed", "crashed", "invalid", "makespan_s",
                  "ci95", "latency_s", "ci95", "wasted_m", "ci95");
  } else {
    std::snprintf(line, sizeof line,
                  "%-*s %8s %9s %8s %7s %7s %11s %6s %8s %8s %10s %9s %8s %9s %10s %8s\n", w,
                  "group", "episodes", "completed", "reached%", "agree%", "valid%", "not_reached",
                  "failed", "crashed", "invalid", "gap_m", "gap_ci95", "path_m", "reach_s",
                  "collisions", "robot-robot");
  }
  out += line;
  for (std::size_t i = 0; i < agg.size(); ++i) {
    const GroupAggregate& a = agg[i];
    if (missions) {
      std::snprintf(line, sizeof line,
                    "%-*s %8d %9d %6d %8d %8d %10.1f %9.1f %10.2f %9.2f %10.2f %8.2f\n", w,
                    names[i].c_str(), a.episodes, a.completed, a.failed, a.crashed, a.invalid,
                    a.makespan_s.mean, a.makespan_s.ci95, a.latency_mean_s.mean,
                    a.latency_mean_s.ci95, a.wasted_m.mean, a.wasted_m.ci95);
    } else {
      std::snprintf(
          line, sizeof line,
          "%-*s %8d %9d %8.1f %7.1f %7.1f %11d %6d %8d %8d %10.3f %9.3f %8.2f %9.1f %10.2f %8.2f\n",
          w, names[i].c_str(), a.episodes, a.completed, a.reached_pct(), a.agreement_pct(),
          a.valid_pct(), a.not_reached, a.failed, a.crashed, a.invalid, a.gap_m.mean, a.gap_m.ci95,
          a.path_m.mean, a.reach_s.mean, a.collisions.mean, a.robot_collisions.mean);
    }
    out += line;
  }
  return out;
}

}  // namespace garcia::episode
