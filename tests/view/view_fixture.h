// Shared set-up of the view tests: the arena binary, node with the npm packages installed in
// the build directory, and episodes run once per test program (default: ports 32000-32001,
// robot-failure: 32010-32011), each with --view and --mcap.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "../episode/test_support.h"

namespace garcia::view::testing {

using episode::testing::run_command;
using episode::testing::TempDir;

inline std::string arena() { return std::string(GARCIA_BINARY_DIR) + "/arena"; }

// `node SCRIPT ARGS` with the build directory's node_modules and Debian's chromium.
inline int run_node(const std::string& script, const std::string& args, std::string* out) {
  const std::string cmd = "NODE_PATH='" + std::string(GARCIA_VIEW_NODE_PATH) + "' CHROMIUM='" +
                          GARCIA_CHROMIUM + "' '" + GARCIA_NODE + "' '" +
                          GARCIA_VIEW_TEST_DIR + "/" + script + "' " + args;
  return run_command(cmd, out);
}

// The last line of a script's output as JSON (its summary), or null.
inline nlohmann::json last_json_line(const std::string& out) {
  std::size_t end = out.find_last_not_of('\n');
  if (end == std::string::npos) return nullptr;
  const std::size_t start = out.rfind('\n', end);
  const std::string line = out.substr(start == std::string::npos ? 0 : start + 1, end - start);
  return nlohmann::json::parse(line, nullptr, false);
}

// One episode run with --view and --mcap into its own directory, once per program.
struct RunEpisode {
  std::unique_ptr<TempDir> dir;
  int exit_code = -1;
  std::string output;
  std::string mcap() const { return dir->file("run.mcap"); }
};

inline const RunEpisode& episode_run(const std::string& scenario, int udp) {
  static std::map<std::string, RunEpisode> runs;
  auto it = runs.find(scenario);
  if (it != runs.end()) return it->second;
  RunEpisode r;
  r.dir = std::make_unique<TempDir>("view-" + std::to_string(udp));
  const std::string file =
      scenario.empty() ? "" : "'" + (episode::testing::source_dir() / "scenarios" / scenario).string() + "' ";
  r.exit_code = run_command("'" + arena() + "' run " + file + "--udp-port " + std::to_string(udp) +
                                " --tcp-port " + std::to_string(udp + 1) + " --out '" + r.dir->str() +
                                "' --no-image --quiet --view --mcap '" + r.mcap() + "'",
                            &r.output);
  return runs.emplace(scenario, std::move(r)).first->second;
}

inline const RunEpisode& default_run() { return episode_run("", 32000); }
inline const RunEpisode& failure_run() { return episode_run("robot-failure.json", 32010); }

}  // namespace garcia::view::testing
