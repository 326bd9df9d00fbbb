#include "episode/slurm_sweep_file.h"

#include <filesystem>
#include <stdexcept>

#include "episode/records_json.h"
#include "episode/scenario_json.h"

namespace garcia::episode {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kFormat = "garcia-arena slurm sweep 1";  // bumped on a layout change

json episode_json(const SweepEpisode& e) {
  return json{{"index", e.index},         {"id", e.id},
              {"allocator", e.allocator}, {"robots", e.robots},
              {"targets", e.targets},     {"seed", e.seed},
              {"loss", e.loss},           {"dir", e.scenario.outputs.dir},
              {"planner", e.planner},     {"arena", e.arena},
              {"radio_range", e.radio_range}};
}

json submission_json(const SlurmSubmission& s) {
  json states = json::object();
  for (const auto& [task, state] : s.task_states) states[std::to_string(task)] = state;
  return json{
      {"job_id", s.job_id}, {"script", s.script}, {"tasks", s.tasks}, {"task_states", states}};
}

}  // namespace

void write_slurm_sweep(const SlurmSweep& sweep, const std::string& dir) {
  json j{{"format", kFormat},
         {"arena", sweep.arena_exe},
         {"arena_args", sweep.arena_args},
         {"episode_wall_limit_s", sweep.episode_wall_limit_s},
         {"slurm", to_json(sweep.options)},
         {"episodes", json::array()},
         {"submissions", json::array()}};
  for (const auto& e : sweep.episodes) j["episodes"].push_back(episode_json(e));
  for (const auto& s : sweep.submissions) j["submissions"].push_back(submission_json(s));
  const fs::path path = fs::path(dir) / kSlurmSweepFile;
  const fs::path tmp = fs::path(dir) / (std::string(kSlurmSweepFile) + ".tmp");
  write_json_file(tmp.string(), j);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot write " + path.string() + ": " + ec.message());
}

SlurmSweep read_slurm_sweep(const std::string& dir) {
  const std::string path = (fs::path(dir) / kSlurmSweepFile).string();
  const json j = read_json_file(path, "slurm sweep",
                                " (is it the directory of an `arena sweep --backend slurm`?)");
  SlurmSweep s;
  try {
    if (j.at("format").get<std::string>() != kFormat) {
      throw std::invalid_argument("format is '" + j["format"].get<std::string>() +
                                  "', this arena reads '" + kFormat + "'");
    }
    s.arena_exe = j.at("arena").get<std::string>();
    s.arena_args = j.at("arena_args").get<std::vector<std::string>>();
    s.episode_wall_limit_s = j.at("episode_wall_limit_s").get<double>();
    s.options = parse_slurm_options(ObjectReader(j.at("slurm"), "slurm sweep", "slurm"));
    for (const json& e : j.at("episodes")) {
      SweepEpisode ep;
      ep.index = e.at("index").get<int>();
      ep.id = e.at("id").get<std::string>();
      const fs::path scenario = fs::path(dir) / ep.id / "scenario.json";
      if (fs::exists(scenario)) {
        try {
          ep.scenario = load_scenario_file(scenario.string());
        } catch (const std::exception&) {
          // The summary needs only the axis values below; a damaged scenario file is no loss.
        }
      }
      ep.allocator = e.at("allocator").get<std::string>();
      ep.robots = e.at("robots").get<int>();
      ep.targets = e.at("targets").get<int>();
      ep.seed = e.at("seed").get<std::uint64_t>();
      ep.loss = e.at("loss").get<double>();
      // Absent in files written before the planner and arena axes: the scenario's values.
      ep.planner = e.value("planner", ep.scenario.planner);
      ep.arena = e.value("arena", ep.scenario.arena);
      ep.radio_range = e.value("radio_range", 0.0);  // absent before the radio_ranges axis
      ep.scenario.outputs.dir = e.at("dir").get<std::string>();
      if (ep.index != static_cast<int>(s.episodes.size()) || ep.id.empty() ||
          ep.id.find('/') != std::string::npos) {
        throw std::invalid_argument("episode " + std::to_string(s.episodes.size()) +
                                    " has a bad index or id");
      }
      s.episodes.push_back(std::move(ep));
    }
    for (const json& sj : j.at("submissions")) {
      SlurmSubmission sub;
      sub.job_id = sj.at("job_id").get<std::string>();
      sub.script = sj.at("script").get<std::string>();
      sub.tasks = sj.at("tasks").get<std::vector<std::vector<int>>>();
      for (const auto& task : sub.tasks) {
        for (int i : task) {
          if (i < 0 || i >= static_cast<int>(s.episodes.size())) {
            throw std::invalid_argument("a submission names episode " + std::to_string(i) + " of " +
                                        std::to_string(s.episodes.size()));
          }
        }
      }
      for (const auto& [task, state] : sj.at("task_states").items()) {
        sub.task_states[std::stoi(task)] = state.get<std::string>();
      }
      s.submissions.push_back(std::move(sub));
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  } catch (const json::exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  } catch (const std::out_of_range& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return s;
}

}  // namespace garcia::episode
