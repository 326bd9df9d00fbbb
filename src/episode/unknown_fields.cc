#include "episode/unknown_fields.h"

#include <algorithm>
#include <stdexcept>

#include "episode/json_fields.h"

namespace garcia::episode {

using nlohmann::json;

namespace {

using Table = std::vector<std::pair<std::string, std::vector<std::string>>>;

// Levenshtein distance between two short keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

const std::vector<std::string>& keys_of(const std::string& pattern) {
  for (const auto& [p, keys] : scenario_field_table()) {
    if (p == pattern) return keys;
  }
  throw std::logic_error("unknown_fields: no table entry " + pattern);
}

// Checks `parent[key]` as one object, or each element of it as one when `each` is set.
void check_member(const json& parent, const std::string& key, bool each) {
  const auto it = parent.find(key);
  if (it == parent.end()) return;
  if (!each) {
    reject_unknown_keys(*it, "scenario", key, keys_of(key));
    return;
  }
  if (!it->is_array()) return;  // the reader says it should be an array
  for (std::size_t i = 0; i < it->size(); ++i) {
    reject_unknown_keys((*it)[i], "scenario", index_path(key, i), keys_of(key + "[]"));
  }
}

}  // namespace

const Table& scenario_field_table() {
  static const Table table = {
      {"",
       {"name", "arena", "robots", "targets", "allocator", "planner", "seed", "clock", "physics",
        "network", "time_limit_s", "reach_radius_m", "outputs", "mission", "events", "radio"}},
      {"robots[]", {"row", "col", "facing"}},
      {"targets[]", {"row", "col", "appear_s", "service_s"}},
      {"allocator", {"name", "plugin", "costs", "params"}},
      {"clock", {"mode", "rtf"}},
      {"physics", {"tiles", "threads"}},
      {"network",
       {"udp_port", "tcp_port", "host_address", "robot_base", "broadcast", "loss", "host", "bind",
        "allow_hosts", "expected_robots", "control_key_file", "control_auth"}},
      {"outputs",
       {"dir", "trajectories", "messages", "image", "image_width", "image_height",
        "sample_period_s"}},
      {"mission", {"replan", "serve_radius_m", "silence_timeout_s"}},
      {"radio",
       {"model", "range_m", "drop_prob", "antenna_height_m", "capacity_bps", "tx_power_dbm",
        "l0_db", "d0_m", "exponent", "sigma_db", "noise_floor_dbm", "walls", "per_byte",
        "host_cell", "host_range_m", "vfc"}},
      // Which of these an event may hold depends on its kind: the event reader says that.
      {"events[]", {"at_s", "kind", "robot", "target", "for_s", "p"}},
  };
  return table;
}

std::string nearest_key(const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = 0;
  for (const std::string& k : known) {
    const std::size_t d = edit_distance(key, k);
    const bool prefix = std::min(key.size(), k.size()) >= 3 &&
                        (key.rfind(k, 0) == 0 || k.rfind(key, 0) == 0);
    // Close: at most 2 edits (1 for keys of up to 3 letters), or one is the other's prefix.
    const std::size_t limit = std::max(key.size(), k.size()) <= 3 ? 1 : 2;
    if (d > limit && !prefix) continue;
    if (best.empty() || d < best_d) {
      best = k;
      best_d = d;
    }
  }
  return best;
}

void reject_unknown_keys(const json& j, const std::string& what, const std::string& path,
                         const std::vector<std::string>& known) {
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
    std::string hint;
    if (const std::string near = nearest_key(it.key(), known); !near.empty()) {
      hint = "did you mean '" + near + "'? ";
    }
    std::string allowed;
    for (const std::string& k : known) allowed += (allowed.empty() ? "" : ", ") + k;
    throw std::invalid_argument(what + ": " + join_path(path, it.key()) + ": unknown field (" +
                                hint + "allowed here: " + allowed + ")");
  }
}

void reject_unknown_scenario_fields(const json& j) {
  if (!j.is_object()) return;
  reject_unknown_keys(j, "scenario", "", keys_of(""));
  for (const char* key : {"robots", "targets", "events"}) check_member(j, key, true);
  // An allocator given as a name only is a string: nothing to check.
  for (const char* key :
       {"allocator", "clock", "physics", "network", "outputs", "mission", "radio"}) {
    check_member(j, key, false);
  }
}

}  // namespace garcia::episode
