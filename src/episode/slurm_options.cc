#include "episode/slurm_options.h"

#include <stdexcept>

namespace garcia::episode {

using nlohmann::json;

SlurmOptions parse_slurm_options(ObjectReader r) {
  SlurmOptions o;
  r.get("partition", &o.partition);
  r.get("time", &o.time);
  r.get("array_parallelism", &o.array_parallelism);
  r.get("episodes_per_task", &o.episodes_per_task);
  const auto args = r.array("sbatch_args");
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (!args[i]->is_string()) {
      throw std::invalid_argument(r.what() + ": " + index_path(r.field("sbatch_args"), i) +
                                  ": expected a string");
    }
    o.sbatch_args.push_back(args[i]->get<std::string>());
  }
  r.reject_unknown();
  check_slurm_options(o, r.what() + ": " + join_path(r.path(), ""));
  return o;
}

json to_json(const SlurmOptions& o) {
  return json{{"partition", o.partition},
              {"time", o.time},
              {"array_parallelism", o.array_parallelism},
              {"episodes_per_task", o.episodes_per_task},
              {"sbatch_args", o.sbatch_args}};
}

void check_slurm_options(const SlurmOptions& o, const std::string& where) {
  auto bad = [&](const std::string& field, const std::string& message) {
    throw std::invalid_argument(where + field + ": " + message);
  };
  auto one_line = [&](const std::string& field, const std::string& v) {
    if (v.find_first_of("\n\r") != std::string::npos) bad(field, "must be one line");
  };
  one_line("partition", o.partition);
  one_line("time", o.time);
  if (o.partition.find_first_of(" \t'\"") != std::string::npos) {
    bad("partition", "a partition name has no spaces or quotes");
  }
  if (o.time.find_first_not_of("0123456789:-") != std::string::npos) {
    bad("time", "expected a Slurm time limit: minutes, MM:SS, HH:MM:SS or D-HH:MM:SS");
  }
  if (o.array_parallelism < 0 || o.array_parallelism > 100000) {
    bad("array_parallelism", "must be 0 (no limit) .. 100000");
  }
  if (o.episodes_per_task < 1 || o.episodes_per_task > 100000) {
    bad("episodes_per_task", "must be 1..100000");
  }
  for (std::size_t i = 0; i < o.sbatch_args.size(); ++i) {
    const std::string& a = o.sbatch_args[i];
    one_line("sbatch_args[" + std::to_string(i) + "]", a);
    const std::string field = "sbatch_args[" + std::to_string(i) + "]";
    if (a.rfind("-", 0) != 0) bad(field, "an sbatch option starts with -");
    for (const std::string own : {"--array", "--output", "--error", "--parsable"}) {
      if (a == own || a.rfind(own + "=", 0) == 0) bad(field, own + " is set by the sweep itself");
    }
    for (const std::string own : {"-a", "-o", "-e"}) {
      if (a.rfind(own, 0) == 0) bad(field, own + " is set by the sweep itself");
    }
  }
}

}  // namespace garcia::episode
