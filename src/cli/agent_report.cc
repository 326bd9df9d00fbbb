#include "cli/agent_report.h"

namespace garcia::cli {

nlohmann::json agent_result_json(const agents::AgentResult& r) {
  nlohmann::json j;
  j["address"] = r.address;
  j["name"] = r.name;
  j["decisions"] = nlohmann::json::array();
  for (const agents::DecisionRecord& d : r.decisions) j["decisions"].push_back(episode::to_json(d));
  j["final_cell"] = episode::wire_cell_json(r.final_cell);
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
          {"duplicated", s.duplicated},
          {"auth_verified", s.auth_verified},
          {"auth_untagged", s.auth_untagged},
          {"auth_refused", s.auth_refused}};
}

}  // namespace garcia::cli
