// Tests of src/episode/slurm_options.*, slurm_script.* and slurm_sweep_file.*, and of what
// slurm_backend's collect and resume make of the files an array task leaves, without a
// cluster: the sbatch script is run by bash as Slurm would run one task of it (the real arena
// binary runs the episodes), squeue is out of PATH. Ports 24520-24539.
#include "episode/slurm_script.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "episode/catalog.h"
#include "episode/default_scenario.h"
#include "episode/scenario_json.h"
#include "episode/slurm_backend.h"
#include "episode/slurm_sweep_file.h"
#include "episode/sweep_spec.h"
#include "physics/scene_builder.h"
#include "test_support.h"

namespace garcia::episode {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::TempDir;

// The default scenario without its image, `allocators` x seeds 1, 2.
json small_spec(const std::string& out, int base_port, std::vector<std::string> allocators) {
  json base = to_json(default_scenario());
  base["outputs"]["image"] = false;
  return json{{"base", base},
              {"allocators", allocators},
              {"seeds", {1, 2}},
              {"out", out},
              {"base_port", base_port}};
}

std::string error_of(const json& spec) {
  try {
    parse_sweep_spec(spec, ".");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Hides squeue (and sbatch) for the lifetime of the object: PATH is an empty directory.
class NoSlurmOnPath {
 public:
  explicit NoSlurmOnPath(const std::string& empty_dir) : old_(::getenv("PATH")) {
    fs::create_directories(empty_dir);
    ::setenv("PATH", empty_dir.c_str(), 1);
  }
  ~NoSlurmOnPath() { ::setenv("PATH", old_.c_str(), 1); }

 private:
  std::string old_;  // PATH before
};

// A recorded sweep of `spec` as submit_slurm_sweep leaves it, with job id "7" and tasks as
// given, but without sbatch; returns it with slurm/submit-1.sbatch written.
SlurmSweep recorded_sweep(const json& spec, const std::string& dir, double wall_limit_s,
                          std::vector<std::vector<int>> tasks) {
  SlurmSweep s;
  s.arena_exe = fs::absolute(std::string(GARCIA_BINARY_DIR) + "/arena").string();
  s.arena_args = {"--log-level", "warn"};
  s.episode_wall_limit_s = wall_limit_s;
  const SweepSpec parsed = parse_sweep_spec(spec, ".");
  s.options = parsed.slurm;
  s.episodes = expand_sweep(parsed, builtin_catalog(default_models_dir()));
  write_episode_scenarios(s.episodes);
  SlurmSubmission sub;
  sub.job_id = "7";
  sub.script = "slurm/submit-1.sbatch";
  sub.tasks = std::move(tasks);
  s.submissions.push_back(sub);
  fs::create_directories(fs::path(dir) / "slurm");
  std::ofstream(fs::path(dir) / sub.script)
      << slurm_script(s, sub, s.options, fs::absolute(dir).string());
  write_slurm_sweep(s, dir);
  return s;
}

// Runs array task `task` of job 7 of the script in `dir` as slurmd would; returns its exit.
int run_task(const std::string& dir, int task) {
  std::string out;
  const int rc = testing::run_command("cd '" + dir + "' && SLURM_ARRAY_JOB_ID=7 " +
                                          "SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
                                          " bash slurm/submit-1.sbatch",
                                      &out);
  if (rc != 0) std::fprintf(stderr, "task %d: %s\n", task, out.c_str());
  return rc;
}

TEST(SlurmOptions, TheSpecsSlurmBlockIsReadAndChecked) {
  json j = small_spec("x", 24520, {"hungarian"});
  j["slurm"] = {{"partition", "short"},
                {"time", "0:30:00"},
                {"array_parallelism", 4},
                {"episodes_per_task", 3},
                {"sbatch_args", {"--account=robots", "--mem=2G"}}};
  const SweepSpec s = parse_sweep_spec(j, ".");
  EXPECT_EQ(s.slurm.partition, "short");
  EXPECT_EQ(s.slurm.time, "0:30:00");
  EXPECT_EQ(s.slurm.array_parallelism, 4);
  EXPECT_EQ(s.slurm.episodes_per_task, 3);
  EXPECT_EQ(s.slurm.sbatch_args, (std::vector<std::string>{"--account=robots", "--mem=2G"}));
  EXPECT_EQ(parse_sweep_spec(small_spec("x", 24520, {"hungarian"}), ".").slurm.episodes_per_task,
            1);  // no block: one episode per task

  auto with = [&](const json& block) {
    json k = small_spec("x", 24520, {"hungarian"});
    k["slurm"] = block;
    return error_of(k);
  };
  EXPECT_NE(with({{"time", "soon"}}).find("slurm.time"), std::string::npos);
  EXPECT_NE(with({{"episodes_per_task", 0}}).find("slurm.episodes_per_task"), std::string::npos);
  EXPECT_NE(with({{"array_parallelism", -1}}).find("slurm.array_parallelism"), std::string::npos);
  EXPECT_NE(with({{"sbatch_args", {"--array=0-9"}}}).find("set by the sweep itself"),
            std::string::npos);
  EXPECT_NE(with({{"sbatch_args", {"-o", "x"}}}).find("slurm.sbatch_args[0]"), std::string::npos);
  EXPECT_NE(with({{"sbatch_args", {"account=x"}}}).find("starts with -"), std::string::npos);
  EXPECT_NE(with({{"partition", "a b"}}).find("slurm.partition"), std::string::npos);
  EXPECT_NE(with({{"nodes", 2}}).find("slurm.nodes: unknown field"), std::string::npos)
      << with({{"nodes", 2}});
}

TEST(SlurmScript, HoldsTheArrayTheOptionsAndEachTasksSlice) {
  TempDir tmp("slurm-script");
  json spec = small_spec(tmp.file("sw"), 24520, {"column-decided", "hungarian"});
  spec["slurm"] = {{"partition", "short"},
                   {"time", "10"},
                   {"array_parallelism", 1},
                   {"sbatch_args", {"--qos=low"}}};
  const SlurmSweep s = recorded_sweep(spec, tmp.file("sw"), 900, {{0, 2}, {1, 3}});
  const std::string text = testing::read_file(tmp.file("sw/slurm/submit-1.sbatch"));
  EXPECT_NE(text.find("#SBATCH --array=0-1%1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("#SBATCH --partition=short\n"), std::string::npos);
  EXPECT_NE(text.find("#SBATCH --time=10\n"), std::string::npos);
  EXPECT_NE(text.find("#SBATCH --qos=low\n"), std::string::npos);
  EXPECT_NE(text.find("#SBATCH --output=" + fs::absolute(tmp.file("sw")).string() +
                      "/slurm/task-%A_%a.out\n"),
            std::string::npos);
  EXPECT_NE(text.find("  0) episodes=('" + s.episodes[0].id + "' '" + s.episodes[2].id + "')"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  1) episodes=('" + s.episodes[1].id + "' '" + s.episodes[3].id + "')"),
            std::string::npos);
  EXPECT_NE(text.find("arena='" + s.arena_exe + "'"), std::string::npos);
  // A sweep directory that cannot go into an #SBATCH line is refused, not written broken.
  EXPECT_THROW(slurm_script(s, s.submissions[0], s.options, "/tmp/my sweep"),
               std::invalid_argument);
  // The record reads back as written.
  const SlurmSweep back = read_slurm_sweep(tmp.file("sw"));
  ASSERT_EQ(back.episodes.size(), 4u);
  EXPECT_EQ(back.episodes[3].id, s.episodes[3].id);
  EXPECT_EQ(back.episodes[3].scenario.network.udp_port, 24526);  // from its scenario.json
  EXPECT_EQ(back.submissions.at(0).tasks, s.submissions[0].tasks);
  EXPECT_EQ(back.options.partition, "short");
  EXPECT_EQ(back.arena_exe, s.arena_exe);
}

TEST(SlurmScript, ATaskRunsItsSliceAndCollectExplainsTheRest) {
  TempDir tmp("slurm-task");
  const std::string dir = tmp.file("sw");
  SlurmSweep s = recorded_sweep(small_spec(dir, 24530, {"column-decided", "hungarian"}), dir, 240,
                                {{0, 2}, {1, 3}});
  ASSERT_EQ(run_task(dir, 0), 0);  // task 1 "never started"; task 0 ran episodes 0 and 2
  for (int i : {0, 2}) {
    const auto st = read_episode_status(tmp.file("sw/" + s.episodes[i].id));
    ASSERT_TRUE(st.has_value()) << i;
    EXPECT_EQ(st->state, EpisodeStatus::State::kEnded);
    EXPECT_EQ(st->task, "7_0");
    EXPECT_EQ(st->exit_code, 0);
    EXPECT_FALSE(st->wall_limit);
  }
  // Slurm's line in task 1's output says why it ended; no squeue to ask.
  std::ofstream(tmp.file("sw/slurm/task-7_1.out"))
      << "slurmstepd-node: error: *** JOB 9 ON node CANCELLED AT 2026-01-01T00:00:00 DUE TO "
         "TIME LIMIT ***\n";
  NoSlurmOnPath no_slurm(tmp.file("empty-bin"));
  const auto rows = collect_slurm_sweep(s, dir);
  ASSERT_EQ(rows.size(), 4u);
  for (int i : {0, 2}) {
    EXPECT_EQ(rows[i].exit_code, 0) << rows[i].reason;
    EXPECT_EQ(rows[i].reason, "");
    ASSERT_TRUE(rows[i].result.is_object());
    EXPECT_EQ(rows[i].result["outcome"], "completed");
  }
  for (int i : {1, 3}) {
    EXPECT_EQ(rows[i].exit_code, -1);
    EXPECT_FALSE(rows[i].result.is_object());
    EXPECT_EQ(rows[i].reason,
              "array task 7_1 ended before it ran this episode (time limit; see "
              "slurm/task-7_1.out)");
  }
  EXPECT_EQ(slurm_episodes_to_resume(s, dir), (std::vector<int>{1, 3}));
  // An episode that started but has no end: its task was lost while it ran.
  const std::string ep1 = tmp.file("sw/" + s.episodes[1].id);
  std::ofstream(ep1 + "/status.json") << R"({"state": "started", "task": "7_1", "host": "n"})";
  EXPECT_EQ(collect_slurm_sweep(s, dir)[1].reason,
            "array task 7_1 ended while it ran this episode, without a result (time limit; see "
            "slurm/task-7_1.out)");
  // A status left by an earlier submission's task does not count for this one.
  std::ofstream(ep1 + "/status.json")
      << R"({"state": "ended", "task": "3_0", "host": "n", "exit_code": 0, "signal": 0,)"
      << R"( "wall_limit": false})";
  EXPECT_NE(collect_slurm_sweep(s, dir)[1].reason.find("ended before it ran"), std::string::npos);
}

TEST(SlurmScript, AnEpisodeOverItsWallLimitIsKilledAndSaysSo) {
  TempDir tmp("slurm-wall");
  const std::string dir = tmp.file("sw");
  json spec = small_spec(dir, 24538, {"hungarian"});
  spec["seeds"] = {1};
  // Paced at real time, the default episode (19.5 s simulated) cannot end within the 0.3 s
  // limit however fast the machine: a lockstep episode can (0.5 s here, idle).
  spec["base"]["clock"] = {{"mode", "realtime"}, {"rtf", 1.0}};
  SlurmSweep s = recorded_sweep(spec, dir, 0.3, {{0}});
  ASSERT_EQ(run_task(dir, 0), 0);
  const auto st = read_episode_status(tmp.file("sw/" + s.episodes[0].id));
  ASSERT_TRUE(st.has_value());
  EXPECT_TRUE(st->wall_limit);
  EXPECT_EQ(st->signal, 9);
  NoSlurmOnPath no_slurm(tmp.file("empty-bin"));
  const auto rows = collect_slurm_sweep(s, dir);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].reason, "killed after the wall-clock limit of 0.300000 s");
  EXPECT_EQ(slurm_episodes_to_resume(s, dir), (std::vector<int>{0}));  // no result.json
}

}  // namespace
}  // namespace garcia::episode
