#include "cli/agent_report.h"

#include <fstream>
#include <stdexcept>

namespace garcia::cli {
namespace {

nlohmann::json cell_json(const net::Cell& c) {
  if (c.row == net::kUnsetCell || c.col == net::kUnsetCell) return nullptr;
  return nlohmann::json::array({c.row, c.col});
}

nlohmann::json decision_json(const agents::DecisionRecord& d) {
  nlohmann::json j;
  j["index"] = d.index;
  j["outcome"] = d.outcome;
  j["detail"] = d.detail;
  j["allocator"] = d.allocator;
  j["distributed"] = d.distributed;
  j["robots"] = d.robots;
  j["self_row"] = d.self_row;
  j["targets"] = nlohmann::json::array();
  for (const net::Cell& c : d.targets) j["targets"].push_back(cell_json(c));
  j["costs"] = d.costs;
  j["excluded"] = nlohmann::json::array();
  for (const agents::Exclusion& e : d.excluded) {
    j["excluded"].push_back({{"address", e.address}, {"reason", e.reason}});
  }
  j["expected_missing"] = d.expected_missing;
  j["assignment"] = d.assignment;
  j["own_target"] = d.own_target;
  j["rounds"] = d.rounds;
  j["messages"] = d.messages;
  j["converged"] = d.converged;
  j["begin_s"] = d.begin_s;
  j["prefs_sent_s"] = d.prefs_sent_s;
  j["decided_s"] = d.decided_s;
  j["motion_end_s"] = d.motion_end_s;
  j["decide_wall_ms"] = d.decide_wall_ms;
  j["behaviours"] = nlohmann::json::array();
  for (const BehaviorResult& b : d.behaviours) {
    j["behaviours"].push_back({{"id", b.id}, {"param", b.param}, {"status", to_string(b.status)}});
  }
  j["end_cell"] = cell_json(d.end_cell);
  j["end_dir"] = net::dir_name(d.end_dir);
  return j;
}

}  // namespace

nlohmann::json agent_result_json(const agents::AgentResult& r) {
  nlohmann::json j;
  j["address"] = r.address;
  j["name"] = r.name;
  j["decisions"] = nlohmann::json::array();
  for (const agents::DecisionRecord& d : r.decisions) j["decisions"].push_back(decision_json(d));
  j["final_cell"] = cell_json(r.final_cell);
  j["final_dir"] = net::dir_name(r.final_dir);
  j["known_robots"] = r.known_robots;
  j["beacons_sent"] = r.beacons_sent;
  j["messages_handled"] = r.messages_handled;
  j["quit"] = r.quit;
  return j;
}

nlohmann::json endpoint_stats_json(const net::EndpointStats& s) {
  return {{"sent_udp", s.sent_udp},
          {"sent_tcp", s.sent_tcp},
          {"send_failed", s.send_failed},
          {"received", s.received},
          {"own", s.own},
          {"rejected", s.rejected},
          {"ignored", s.ignored},
          {"refused", s.refused},
          {"dropped", s.dropped},
          {"delayed", s.delayed},
          {"duplicated", s.duplicated}};
}

void write_json_file(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write " + path + ": check the directory exists");
}

}  // namespace garcia::cli
