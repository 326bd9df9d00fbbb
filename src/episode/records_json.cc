#include "episode/records_json.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace garcia::episode {

using nlohmann::json;

namespace {

const char* kind_name(BehaviorKind k) {
  switch (k) {
    case BehaviorKind::kMove:
      return "move";
    case BehaviorKind::kPivot:
      return "pivot";
    case BehaviorKind::kWheels:
      return "wheels";
  }
  return "move";
}

}  // namespace

json to_json(const Cell& c) {
  return json{{"row", c.row}, {"col", c.col}};
}

json wire_cell_json(const net::Cell& c) {
  if (c.row == net::kUnsetCell || c.col == net::kUnsetCell) return nullptr;
  return json::array({c.row, c.col});
}

BehaviourOut behaviour_out(const BehaviorResult& b) {
  return {kind_name(b.kind), b.param, to_string(b.status),
          b.started >= 0 ? to_seconds(b.started) : -1.0, to_seconds(b.ended)};
}

json to_json(const BehaviourOut& b) {
  return json{{"kind", b.kind},
              {"param", b.param},
              {"status", b.status},
              {"started_s", b.started_s},
              {"ended_s", b.ended_s}};
}

json to_json(const CollisionOut& c) {
  return json{{"time_s", c.time_s}, {"a", c.a}, {"b", c.b}};
}

json to_json(const FallOut& f) {
  return json{{"time_s", f.time_s}, {"robot", f.robot}};
}

json to_json(const agents::DecisionRecord& d) {
  json j;
  j["index"] = d.index;
  j["outcome"] = d.outcome;
  j["detail"] = d.detail;
  j["allocator"] = d.allocator;
  j["distributed"] = d.distributed;
  j["robots"] = d.robots;
  j["self_row"] = d.self_row;
  j["targets"] = json::array();
  for (const net::Cell& c : d.targets) j["targets"].push_back(wire_cell_json(c));
  j["costs"] = d.costs;
  if (!d.hops.empty()) j["hops"] = d.hops;  // fusion-centre relays: per row, radio hops
  j["excluded"] = json::array();
  for (const agents::Exclusion& e : d.excluded) {
    j["excluded"].push_back({{"address", e.address}, {"reason", e.reason}});
  }
  j["expected_missing"] = d.expected_missing;
  j["assignment"] = d.assignment;
  j["own_target"] = d.own_target;
  j["rounds"] = d.rounds;
  j["iterations"] = d.iterations;
  j["messages"] = d.messages;
  j["converged"] = d.converged;
  j["begin_s"] = d.begin_s;
  j["pulled_in"] = d.pulled_in;
  j["trigger"] = d.trigger;
  j["where_repeats"] = d.where_repeats;
  j["what_repeats"] = d.what_repeats;
  j["prefs_sent_s"] = d.prefs_sent_s;
  j["decided_s"] = d.decided_s;
  j["motion_end_s"] = d.motion_end_s;
  j["decide_wall_ms"] = d.decide_wall_ms;
  j["behaviours"] = json::array();
  for (const BehaviorResult& b : d.behaviours) j["behaviours"].push_back(to_json(behaviour_out(b)));
  j["end_cell"] = wire_cell_json(d.end_cell);
  j["end_dir"] = net::dir_name(d.end_dir);
  return j;
}

json read_json_file(const std::string& path, const std::string& what, const std::string& hint) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw std::runtime_error(what + ": '" + path + "' is a directory; give a JSON file" + hint);
  }
  // fopen, not ifstream: its errno says why ("Permission denied", "No such file or directory").
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    throw std::runtime_error(what + ": cannot open '" + path + "': " + std::strerror(errno) + hint);
  }
  std::string text;
  char buf[65536];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const int read_error = std::ferror(f) ? errno : 0;
  std::fclose(f);
  if (read_error != 0) {
    throw std::runtime_error(what + ": cannot read '" + path + "': " + std::strerror(read_error) +
                             hint);
  }
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(what + ": " + path + " is not valid JSON: " + e.what());
  }
}

void write_json_file(const std::string& path, const json& j) {
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write " + path + ": check the directory exists");
}

}  // namespace garcia::episode
