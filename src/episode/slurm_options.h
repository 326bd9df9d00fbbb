// How a sweep goes to a Slurm cluster: the sbatch options of its job array (a spec's "slurm"
// block, overridden by `arena sweep --slurm-*`). Every field left unset leaves sbatch's or the
// cluster's own default.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "episode/json_fields.h"

namespace garcia::episode {

struct SlurmOptions {
  std::string partition;                 // sbatch --partition; "" = the cluster's default
  std::string time;                      // sbatch --time per array task ("30", "1:00:00"); ""
  int array_parallelism = 0;             // at most this many array tasks at once (%N); 0 = any
  int episodes_per_task = 1;             // the slice of episodes one array task runs, in turn
  std::vector<std::string> sbatch_args;  // more sbatch options as given ("--account=x")
};

// Reads a "slurm" block (throws std::invalid_argument naming the field).
SlurmOptions parse_slurm_options(ObjectReader r);
nlohmann::json to_json(const SlurmOptions& o);  // the same block back

// Throws std::invalid_argument if a value cannot go into a #SBATCH line (a newline, an
// out-of-range count); `where` names the source in the message.
void check_slurm_options(const SlurmOptions& o, const std::string& where);

}  // namespace garcia::episode
