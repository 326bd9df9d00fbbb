#include "episode/radio_result.h"

#include <algorithm>

#include "net/radio.h"

namespace garcia::episode {

using nlohmann::json;

namespace {

// result.json's key for a tap reason: "out of range" -> "out_of_range".
std::string key_of(std::string reason) {
  std::replace(reason.begin(), reason.end(), ' ', '_');
  return reason;
}

json optional_json(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

// Staleness over one robot's decisions: every teammate's age at each decision.
RadioRobotOut robot_out(int index, const agents::AgentResult& ar, double* sum, int* count,
                        std::optional<double>* max) {
  RadioRobotOut out;
  out.index = index;
  double own_sum = 0;
  int own_count = 0;
  for (const agents::DecisionRecord& d : ar.decisions) {
    if (d.heard_s.empty()) continue;  // a round that never built its matrix
    ++out.decisions;
    out.team = d.robots;
    if (!d.hops.empty()) out.hops.push_back(d.hops);
    for (std::size_t row = 0; row < d.heard_s.size(); ++row) {
      if (static_cast<int>(row) == d.self_row) continue;
      const double at = d.self_row >= 0 ? d.heard_s[static_cast<std::size_t>(d.self_row)] : 0;
      const double age = std::max(0.0, at - d.heard_s[row]);
      own_sum += age;
      ++own_count;
      if (!out.staleness_max_s || age > *out.staleness_max_s) out.staleness_max_s = age;
    }
  }
  if (own_count > 0) out.staleness_mean_s = own_sum / own_count;
  *sum += own_sum;
  *count += own_count;
  if (out.staleness_max_s && (!*max || *out.staleness_max_s > **max)) *max = out.staleness_max_s;
  return out;
}

}  // namespace

std::optional<RadioOut> radio_out(const Scenario& s, const std::vector<agents::AgentResult>& results,
                                  const std::vector<std::string>& addresses,
                                  const net::TapCounters& tap) {
  if (!net::radio_active(s.radio.config)) return std::nullopt;
  RadioOut out;
  out.model = s.radio.model;
  out.vfc = s.radio.vfc;
  for (net::RadioLoss l : {net::RadioLoss::kOutOfRange, net::RadioLoss::kBlocked,
                           net::RadioLoss::kFaded, net::RadioLoss::kOverCapacity}) {
    const auto it = tap.lost_by_reason.find(net::radio_loss_name(l));
    const std::uint64_t n = it == tap.lost_by_reason.end() ? 0 : it->second.messages;
    out.lost[key_of(net::radio_loss_name(l))] = n;
    out.lost_total += n;
  }
  double sum = 0;
  int count = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    RadioRobotOut r = robot_out(static_cast<int>(i), results[i], &sum, &count,
                                &out.staleness_max_s);
    if (r.team.size() == addresses.size()) ++out.full_views;
    for (const auto& h : r.hops) {
      for (int x : h) out.hops_max = std::max(out.hops_max, x);
    }
    out.robots.push_back(std::move(r));
  }
  if (count > 0) out.staleness_mean_s = sum / count;
  return out;
}

json to_json(const RadioOut& r) {
  json robots = json::array();
  for (const RadioRobotOut& ro : r.robots) {
    json one = {{"index", ro.index},
                {"team", ro.team},
                {"decisions", ro.decisions},
                {"staleness_mean_s", optional_json(ro.staleness_mean_s)},
                {"staleness_max_s", optional_json(ro.staleness_max_s)}};
    if (r.vfc) one["hops"] = ro.hops;  // per decision, per row of its team
    robots.push_back(std::move(one));
  }
  json out = {{"model", r.model},
              {"lost", r.lost},
              {"lost_total", r.lost_total},
              {"full_views", r.full_views},
              {"robots", robots},
              {"staleness_mean_s", optional_json(r.staleness_mean_s)},
              {"staleness_max_s", optional_json(r.staleness_max_s)}};
  if (r.vfc) {
    out["vfc"] = true;
    out["hops_max"] = r.hops_max;
  }
  return out;
}

}  // namespace garcia::episode
