#include "view/episode_files.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "episode/records_json.h"
#include "episode/scenario_json.h"

namespace garcia::view {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string text_field(const json& j, const char* key, bool required) {
  const auto it = j.find(key);
  if (it == j.end()) {
    if (required) throw std::invalid_argument(std::string("missing field \"") + key + "\"");
    return "";
  }
  if (!it->is_string()) throw std::invalid_argument(std::string("\"") + key + "\" is not text");
  return it->get<std::string>();
}

double number_field(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) {
    throw std::invalid_argument(std::string("\"") + key + "\" is missing or not a number");
  }
  return it->get<double>();
}

}  // namespace

std::vector<TapLine> read_messages_jsonl(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<TapLine> out;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    try {
      const json j = json::parse(line);
      if (!j.is_object()) throw std::invalid_argument("not a JSON object");
      TapLine t;
      t.sim_s = number_field(j, "sim_s");
      t.wall_s = j.contains("wall_s") ? number_field(j, "wall_s") : 0.0;
      t.at = text_field(j, "at", true);
      t.src = text_field(j, "src", true);
      t.dst = text_field(j, "dst", true);
      t.transport = text_field(j, "transport", true);
      const double bytes = number_field(j, "bytes");
      if (bytes < 0) throw std::invalid_argument("\"bytes\" is negative");
      t.bytes = static_cast<std::size_t>(bytes);
      t.type = text_field(j, "type", true);
      t.verdict = text_field(j, "verdict", true);
      t.reason = text_field(j, "reason", false);
      out.push_back(std::move(t));
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ":" + std::to_string(lineno) +
                               ": not a message record (" + e.what() +
                               "); the file should be the messages.jsonl of an `arena run`");
    }
  }
  return out;
}

EpisodeFiles read_episode_dir(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw std::runtime_error(dir + " is not a directory; give the --out directory of an "
                                   "`arena run` (with result.json and trajectories.csv)");
  }
  EpisodeFiles f;
  f.dir = dir;
  const std::string result_path = (fs::path(dir) / "result.json").string();
  f.result = episode::read_json_file(result_path, "episode",
                                     "; give the --out directory of an `arena run`");
  if (!f.result.is_object() || !f.result.contains("scenario")) {
    throw std::runtime_error(result_path + " has no \"scenario\" field: not an episode's result");
  }
  try {
    f.scenario = episode::parse_scenario(f.result["scenario"]);
  } catch (const std::exception& e) {
    throw std::runtime_error(result_path + ": its scenario does not parse: " + e.what());
  }
  const std::string csv = (fs::path(dir) / "trajectories.csv").string();
  if (!fs::exists(csv, ec)) {
    throw std::runtime_error(csv + " is missing: run the episode with outputs.trajectories on");
  }
  f.samples = episode::read_trajectories_csv(csv);
  const std::string jsonl = (fs::path(dir) / "messages.jsonl").string();
  if (fs::exists(jsonl, ec)) {
    f.messages = read_messages_jsonl(jsonl);
    f.has_messages = true;
  }
  return f;
}

}  // namespace garcia::view
