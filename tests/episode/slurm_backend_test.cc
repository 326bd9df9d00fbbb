// Tests of src/episode/slurm_backend.* (and `arena sweep --backend slurm`, `sweep collect`,
// `sweep resume`) against a real Slurm: each test starts a single-node cluster of its own
// (slurm_cluster.sh: munged, slurmctld, slurmd on ports 24580-24583 with state in a temporary
// directory, as root) and stops it by its pid files at the end. Without the Slurm or munge
// programs (scripts/deps.sh installs them) they fail saying so. Sweep ports 24540-24579.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "episode/default_scenario.h"
#include "episode/scenario_json.h"
#include "episode/slurm_script.h"
#include "episode/slurm_sweep_file.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::TempDir;

bool on_path(const std::string& program) {
  return testing::run_command("command -v " + program, nullptr) == 0;
}

// A cluster for the lifetime of the object; SLURM_CONF points at it meanwhile.
class SlurmCluster {
 public:
  // slurmctld and slurmd listen on `port` and `port` + 1.
  SlurmCluster(const std::string& dir, int port) : dir_(dir) {
    std::string out;
    const std::string script = (testing::source_dir() / "tests/episode/slurm_cluster.sh").string();
    ok_ =
        testing::run_command("bash '" + script + "' start '" + dir + "' " + std::to_string(port) +
                                 " " + std::to_string(port + 1) + " " + std::to_string(::getpid()),
                             &out) == 0;
    log_ = out;
    if (ok_) ::setenv("SLURM_CONF", (fs::path(dir) / "slurm.conf").c_str(), 1);
  }
  ~SlurmCluster() {
    const std::string script = (testing::source_dir() / "tests/episode/slurm_cluster.sh").string();
    testing::run_command("bash '" + script + "' stop '" + dir_ + "'", nullptr);
    ::unsetenv("SLURM_CONF");
  }
  bool ok() const { return ok_; }                  // the node takes jobs
  const std::string& log() const { return log_; }  // what start printed

 private:
  std::string dir_;  // config, state, logs, pid files
  bool ok_ = false;  // started
  std::string log_;  // start's output
};

// scripts/deps.sh installs Slurm and munge, so a missing program is a broken set-up: the test
// fails saying so (a skip would let the suite pass without ever meeting a real Slurm).
#define REQUIRE_SLURM()                                                                     \
  for (const char* b : {"sbatch", "squeue", "scancel", "slurmctld", "slurmd", "munged"}) { \
    ASSERT_TRUE(on_path(b)) << b << " is not installed (scripts/deps.sh installs it)";      \
  }

using testing::arena_binary;

// 2 allocators x 2 seeds on the default scenario, no image; lockstep (about 0.3 s an episode)
// or `paced` (realtime at 4x: about 5 s, long enough to cancel a task in the middle of one).
std::string write_spec(const TempDir& tmp, int base_port, bool paced = false) {
  json base = to_json(default_scenario());
  base["outputs"]["image"] = false;
  if (paced) base["clock"] = {{"mode", "realtime"}, {"rtf", 4}};
  const json spec{{"base", base},
                  {"allocators", {"column-decided", "hungarian"}},
                  {"seeds", {1, 2}},
                  {"base_port", base_port}};
  const std::string path = tmp.file("spec.json");
  std::ofstream(path) << spec.dump(2);
  return path;
}

// summary.csv without its wall-clock columns, with `dir` made relative to the sweep dir.
std::string comparable_summary(const std::string& sweep_dir) {
  std::istringstream in(testing::read_file(sweep_dir + "/summary.csv"));
  std::string line, out;
  std::vector<std::string> header;
  bool first = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (first) header = cells;
    std::string kept;
    for (std::size_t i = 0; i < cells.size() && i < header.size(); ++i) {
      const std::string& h = header[i];
      if (h == "decision_wall_s" || h == "wall_time_s" || h == "rtf") continue;
      std::string v = cells[i];
      if (!first && h == "dir") v = fs::path(v).filename().string();
      kept += v + ",";
    }
    out += kept + "\n";
    first = false;
  }
  return out;
}

int run(const std::string& args, std::string* out) {
  return testing::run_command("'" + arena_binary() + "' " + args, out);
}

TEST(SlurmSweep, GivesTheSameSummaryAsTheLocalSweep) {
  REQUIRE_SLURM();
  TempDir tmp("slurm-same");
  SlurmCluster cluster(tmp.file("cluster"), 24580);
  ASSERT_TRUE(cluster.ok()) << cluster.log();
  const std::string spec = write_spec(tmp, 24540);
  std::string out;
  ASSERT_EQ(run("sweep '" + spec + "' -q --out '" + tmp.file("local") + "'", &out), 0) << out;
  ASSERT_EQ(run("sweep '" + spec + "' -q --backend slurm --wait --slurm-poll 0.3 --out '" +
                    tmp.file("slurm") + "'",
                &out),
            0)
      << out;
  EXPECT_NE(out.find("Slurm job array"), std::string::npos) << out;
  EXPECT_NE(out.find("4 episodes, 4 completed cleanly"), std::string::npos) << out;
  const std::string local = comparable_summary(tmp.file("local"));
  EXPECT_EQ(comparable_summary(tmp.file("slurm")), local);
  EXPECT_EQ(std::count(local.begin(), local.end(), '\n'), 5);  // header + 4 rows
  EXPECT_NE(local.find(",completed,0,,"), std::string::npos) << local;
  // Each episode ran in an array task of job 1 (a fresh cluster), one task per episode.
  const SlurmSweep s = read_slurm_sweep(tmp.file("slurm"));
  ASSERT_EQ(s.submissions.size(), 1u);
  EXPECT_EQ(s.submissions[0].tasks.size(), 4u);
  for (std::size_t i = 0; i < s.episodes.size(); ++i) {
    const auto st = read_episode_status(tmp.file("slurm/" + s.episodes[i].id));
    ASSERT_TRUE(st.has_value()) << s.episodes[i].id;
    EXPECT_EQ(st->task, s.submissions[0].job_id + "_" + std::to_string(i));
    EXPECT_TRUE(fs::exists(tmp.file("slurm/slurm/task-" + st->task + ".out")));
    EXPECT_EQ(s.submissions[0].task_states.at(static_cast<int>(i)), "COMPLETED");
  }
}

TEST(SlurmSweep, ACancelledTaskLeavesReasonsAndResumeRunsOnlyTheMissing) {
  REQUIRE_SLURM();
  TempDir tmp("slurm-resume");
  SlurmCluster cluster(tmp.file("cluster"), 24582);
  ASSERT_TRUE(cluster.ok()) << cluster.log();
  const std::string spec = write_spec(tmp, 24560, true);
  const std::string dir = tmp.file("sw");
  std::string out;
  // Two tasks of two episodes (task 0: episodes 0, 2; task 1: 1, 3), one at a time.
  ASSERT_EQ(run("sweep '" + spec + "' -q --backend slurm --slurm-episodes-per-task 2 " +
                    "--slurm-array-parallelism 1 --out '" + dir + "'",
                &out),
            0)
      << out;
  SlurmSweep s = read_slurm_sweep(dir);
  ASSERT_EQ(s.submissions.size(), 1u);
  const std::string job = s.submissions[0].job_id;
  ASSERT_EQ(s.submissions[0].tasks, (std::vector<std::vector<int>>{{0, 2}, {1, 3}}));
  // Cancel task 1 once it runs its first episode (episode 1).
  const std::string ep1 = dir + "/" + s.episodes[1].id;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  bool started = false;
  while (!started && std::chrono::steady_clock::now() < deadline) {
    const auto st = read_episode_status(ep1);
    started = st && st->task == job + "_1";
    if (!started) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(started) << "task 1 never started episode 1";
  ASSERT_EQ(testing::run_command("scancel " + job + "_1", &out), 0) << out;
  // Two episodes lost with their task: the collected sweep says so in its exit status.
  ASSERT_EQ(run("sweep collect --wait '" + dir + "'", &out), 5) << out;
  EXPECT_NE(out.find("4 episodes, 2 completed cleanly, 2 with a reason, 2 without an outcome"),
            std::string::npos)
      << out;
  const std::string summary = testing::read_file(dir + "/summary.csv");
  EXPECT_NE(summary.find("array task " + job +
                         "_1 was stopped (SIGTERM) while it ran this "
                         "episode (cancelled; see slurm/task-" +
                         job + "_1.out)"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("array task " + job + "_1 ended before it ran this episode (cancelled"),
            std::string::npos)
      << summary;
  const std::string agg = testing::read_file(dir + "/aggregate.csv");
  // Per allocator (the only varied axis): 2 episodes, 1 completed, 1 failure, 0 not_reached,
  // 0 failed, 1 crashed (lost with its task).
  EXPECT_NE(agg.find("\ncolumn-decided,thesis-grid,thesis-10x8,3,4,0,2,1,1,0,0,1,"),
            std::string::npos)
      << agg;
  EXPECT_NE(agg.find("\nhungarian,thesis-grid,thesis-10x8,3,4,0,2,1,1,0,0,1,"), std::string::npos)
      << agg;
  // Resume submits episodes 1 and 3 only, as a second array; then every episode has a result.
  ASSERT_EQ(run("sweep resume -q --wait --slurm-poll 0.3 '" + dir + "'", &out), 0) << out;
  EXPECT_NE(out.find("2 episodes as Slurm job array"), std::string::npos) << out;
  EXPECT_NE(out.find("4 episodes, 4 completed cleanly"), std::string::npos) << out;
  s = read_slurm_sweep(dir);
  ASSERT_EQ(s.submissions.size(), 2u);
  EXPECT_EQ(s.submissions[1].tasks, (std::vector<std::vector<int>>{{1, 3}}));
  const std::string job2 = s.submissions[1].job_id;
  EXPECT_NE(job2, job);
  for (int i : {0, 2}) {  // not run again
    EXPECT_EQ(read_episode_status(dir + "/" + s.episodes[i].id)->task, job + "_0");
  }
  for (int i : {1, 3}) {
    EXPECT_EQ(read_episode_status(dir + "/" + s.episodes[i].id)->task, job2 + "_0");
  }
  const std::string full = testing::read_file(dir + "/summary.csv");
  EXPECT_EQ(full.find("array task"), std::string::npos) << full;
  // Nothing is left to resume.
  ASSERT_EQ(run("sweep resume '" + dir + "'", &out), 0) << out;
  EXPECT_NE(out.find("nothing to resume"), std::string::npos) << out;
}

}  // namespace
}  // namespace garcia::episode
