#include "episode/slurm_script.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace garcia::episode {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A word for bash, single-quoted.
std::string sh_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// A path that goes into a #SBATCH line, where sbatch splits on spaces and expands '%'.
void check_sbatch_path(const std::string& p) {
  if (p.find_first_of(" \t\n\r'\"%\\") != std::string::npos) {
    throw std::invalid_argument("slurm sweep: the sweep directory '" + p +
                                "' has a space, quote, backslash or '%', which an #SBATCH "
                                "--output line cannot hold; choose another --out");
  }
}

// The per-episode loop every array task runs (bash). `$episodes` holds its slice.
constexpr const char* kLoop = R"SH(task="${SLURM_ARRAY_JOB_ID:-0}_${SLURM_ARRAY_TASK_ID}"
host="$(hostname)"
# Slurm sends SIGTERM to every process of the task at its time limit or on scancel: `arena run`
# dies of it, and the episode it ran is marked interrupted instead of failed.
terminated=0
trap 'terminated=1' TERM
status() {  # status DIR JSON: replace DIR/status.json in one rename
  printf '%s\n' "$2" > "$1/status.json.tmp" && mv -f "$1/status.json.tmp" "$1/status.json"
}
for id in "${episodes[@]}"; do
  [ "$terminated" = 1 ] && exit 143
  dir="$sweep/$id"
  rm -f "$dir/result.json"
  status "$dir" "{\"state\": \"started\", \"task\": \"$task\", \"host\": \"$host\"}"
  start_ns=$(date +%s%N)
  timeout -s KILL "$wall_limit_s" "$arena" "${arena_args[@]}" run "$dir/scenario.json" \
    --out "$dir" --quiet > "$dir/log.txt" 2>&1 < /dev/null
  rc=$?
  wall_ms=$(( ($(date +%s%N) - start_ns) / 1000000 ))
  if [ "$terminated" = 1 ]; then
    status "$dir" "{\"state\": \"interrupted\", \"task\": \"$task\", \"host\": \"$host\", \"exit_status\": $rc, \"wall_ms\": $wall_ms}"
    echo "arena sweep: array task $task got SIGTERM while it ran $id" >&2
    exit 143
  fi
  exit_code=$rc; signal=0; wall_limit=false
  if [ "$rc" -gt 128 ]; then exit_code=-1; signal=$((rc - 128)); fi
  if [ "$rc" -eq 137 ] && [ "$wall_ms" -ge "$wall_limit_ms" ]; then wall_limit=true; fi
  status "$dir" "{\"state\": \"ended\", \"task\": \"$task\", \"host\": \"$host\", \"exit_code\": $exit_code, \"signal\": $signal, \"wall_limit\": $wall_limit, \"wall_ms\": $wall_ms}"
done
)SH";

}  // namespace

std::string slurm_script(const SlurmSweep& sweep, const SlurmSubmission& sub,
                         const SlurmOptions& options, const std::string& abs_dir) {
  check_sbatch_path(abs_dir);
  if (sub.tasks.empty()) throw std::invalid_argument("slurm sweep: a submission with no tasks");
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# arena sweep through Slurm: array task i runs its slice of the episodes below in turn,\n"
    << "# each with `arena run` into its directory, and writes <episode>/status.json around it.\n"
    << "#SBATCH --job-name=arena-sweep\n"
    << "#SBATCH --array=0-" << sub.tasks.size() - 1;
  if (options.array_parallelism > 0) s << '%' << options.array_parallelism;
  s << "\n#SBATCH --output=" << abs_dir << "/slurm/task-%A_%a.out\n"
    << "#SBATCH --ntasks=1\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << '\n';
  if (!options.time.empty()) s << "#SBATCH --time=" << options.time << '\n';
  for (const std::string& a : options.sbatch_args) s << "#SBATCH " << a << '\n';
  s << "set -u\n"
    << "arena=" << sh_quote(sweep.arena_exe) << '\n'
    << "arena_args=(";
  for (std::size_t i = 0; i < sweep.arena_args.size(); ++i) {
    s << (i ? " " : "") << sh_quote(sweep.arena_args[i]);
  }
  char limit[64];
  std::snprintf(limit, sizeof limit, "%.3f", sweep.episode_wall_limit_s);
  s << ")\n"
    << "sweep=" << sh_quote(abs_dir) << '\n'
    << "wall_limit_s=" << limit << '\n'
    << "wall_limit_ms=" << static_cast<long long>(std::ceil(sweep.episode_wall_limit_s * 1000))
    << '\n'
    << "case \"${SLURM_ARRAY_TASK_ID:-}\" in\n";
  for (std::size_t t = 0; t < sub.tasks.size(); ++t) {
    s << "  " << t << ") episodes=(";
    for (std::size_t k = 0; k < sub.tasks[t].size(); ++k) {
      s << (k ? " " : "") << sh_quote(sweep.episodes.at(sub.tasks[t][k]).id);
    }
    s << ") ;;\n";
  }
  s << "  *) echo \"arena sweep: no slice for array task '${SLURM_ARRAY_TASK_ID:-}'\" >&2; "
       "exit 2 ;;\n"
    << "esac\n"
    << kLoop;
  return s.str();
}

std::optional<EpisodeStatus> read_episode_status(const std::string& episode_dir) {
  std::ifstream in(fs::path(episode_dir) / kEpisodeStatusFile);
  if (!in) return std::nullopt;
  const json j = json::parse(in, nullptr, false);
  if (!j.is_object() || !j.contains("state") || !j["state"].is_string()) return std::nullopt;
  EpisodeStatus st;
  const std::string state = j["state"].get<std::string>();
  if (state == "started") {
    st.state = EpisodeStatus::State::kStarted;
  } else if (state == "ended") {
    st.state = EpisodeStatus::State::kEnded;
  } else if (state == "interrupted") {
    st.state = EpisodeStatus::State::kInterrupted;
  } else {
    return std::nullopt;
  }
  st.task = j.value("task", std::string());
  st.host = j.value("host", std::string());
  if (st.state == EpisodeStatus::State::kEnded) {
    const json ec = j.value("exit_code", json());
    const json sig = j.value("signal", json());
    const json wl = j.value("wall_limit", json());
    if (!ec.is_number_integer() || !sig.is_number_integer() || !wl.is_boolean()) {
      return std::nullopt;
    }
    st.exit_code = ec.get<int>();
    st.signal = sig.get<int>();
    st.wall_limit = wl.get<bool>();
  }
  return st;
}

}  // namespace garcia::episode
